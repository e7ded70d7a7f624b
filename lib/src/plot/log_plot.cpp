// The log-plot program (log_plot.hpp): options checked, logs read, figure drawn and written.
#include "rig/plot/log_plot.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <iostream>

#include <fmt/format.h>

#include "rig/io/files.hpp"
#include "rig/io/flag_checks.hpp"
#include "rig/plot/preview.hpp"

namespace rig::plot {

namespace {

// option combinations that cannot be drawn, and sizes that make no picture
void check_options(const PlotOptions& plot, const OutputOptions& output) {
  if (!plot.paths.empty()) {
    if (!plot.panels.empty()) fail_usage("--xy draws paths and cannot be combined with --y or --panel");
    if (!plot.x.empty()) fail_usage("--xy gives its own x column and cannot be combined with --x");
    if (!plot.events.empty()) fail_usage("--events marks changes along a time axis and cannot be combined with --xy");
  }
  if (plot.labels.size() > std::max<std::size_t>(plot.files.size(), 1))
    fail_usage(fmt::format("{} labels for {} input files: give at most one --label per file", plot.labels.size(),
                           std::max<std::size_t>(plot.files.size(), 1)));
  const Page& p = output.page;
  if (!(p.width_px >= 100 && p.width_px <= 20000 && p.height_px >= 100 && p.height_px <= 20000))
    fail_usage(fmt::format("--size {}x{} is out of range: expected 100 to 20000 pixels each way", p.width_px, p.height_px));
  if (!(p.dpi >= 10 && p.dpi <= 2400)) fail_usage(fmt::format("--dpi {} is out of range: expected 10 to 2400", p.dpi));
}

// the size of an input that is a regular file (also stdin redirected from one), else 0
std::uintmax_t input_size(const std::string& path) {
  struct stat st {};
  const bool ok = path == "-" ? ::fstat(STDIN_FILENO, &st) == 0 : ::stat(path.c_str(), &st) == 0;
  return ok && S_ISREG(st.st_mode) ? static_cast<std::uintmax_t>(st.st_size) : 0;
}

// a log's label: --label, else its file name
std::string log_label(const PlotOptions& plot, std::size_t i) {
  if (i < plot.labels.size()) return plot.labels[i];
  if (plot.files.empty() || plot.files[i] == "-") return "stdin";
  return std::filesystem::path(plot.files[i]).filename().string();
}

} // namespace

Picture choose_format(const OutputOptions& output, bool stdout_is_terminal) {
  if (output.format) return *output.format;
  if (output.path.empty() || output.path == "-") return stdout_is_terminal ? Picture::text : Picture::svg;
  std::string ext = std::filesystem::path(output.path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".svg") return Picture::svg;
  if (ext == ".png") return Picture::png;
  if (ext == ".pdf") return Picture::pdf;
  fail_usage(fmt::format("cannot tell the format of '{}' from its extension: use .svg, .png or .pdf, or --format", io::clip_text(output.path, 100)));
}

int log_plot(const LogPlotOptions& options, const io::Streams& streams) {
  const PlotOptions& plot = options.plot;
  const OutputOptions& output = options.output;
  check_options(plot, output);
  const Picture format = choose_format(output, options.out_is_terminal);
  const bool to_stdout = output.path.empty() || output.path == "-";
  // open the output first, so an unwritable path fails before a long read; the file appears
  // only at commit()
  std::optional<io::Output> file;
  if (!to_stdout) file.emplace(output.path, streams.out);

  // the logs; the first one's header decides the default columns
  std::vector<Log> logs;
  const std::vector<std::string> inputs = plot.files.empty() ? std::vector<std::string>{"-"} : plot.files;
  std::vector<std::string> needed;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    io::Input input(inputs[i], streams.in);
    io::CsvReader reader(input.stream(), input.name());
    if (i == 0) needed = needed_columns(plot, reader.columns());
    logs.push_back(read_log(reader, needed, &streams.in == &std::cin || inputs[i] != "-" ? input_size(inputs[i]) : 0));
    logs.back().label = log_label(plot, i);
  }
  const Figure figure = build_figure(plot, logs);

  // the picture, whole, before anything is written
  std::string bytes;
  if (format == Picture::text) {
    TextPage page;
    if (to_stdout && options.out_is_terminal) page = terminal_page();
    bytes = preview(figure, page);
  } else {
    bytes = render(figure, output.page, format == Picture::svg ? Format::svg : format == Picture::png ? Format::png : Format::pdf);
  }
  std::ostream& out = file ? file->stream() : streams.out;
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (file) {
    file->commit();
  } else {
    out.flush();
    if (!out) fail_io("cannot write the output");
  }
  return 0;
}

} // namespace rig::plot
