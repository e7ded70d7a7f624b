// log-plot's command line: panels in order, each --hline in the panel named before it (in the suite, CI).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "rig/io/error.hpp"
#include "rig/cli/log_plot.hpp"

using namespace rig::plot;
using rig::cli::LogPlotCommandLine;

namespace {
LogPlotCommandLine parse(std::vector<std::string> args) {
  CLI::App app{"test"};
  LogPlotCommandLine cl;
  rig::cli::add_log_plot_options(app, cl);
  args.insert(args.begin(), "log-plot");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  app.parse(static_cast<int>(argv.size()), argv.data());
  rig::cli::finish_log_plot(app, cl);
  return cl;
}
} // namespace

TEST_CASE("--y and each --panel make the panels in order; files and labels are kept") {
  const auto cl = parse({"--y", "x,x_ref", "--panel", "theta", "--panel", "voltage,current", "a.csv", "b.csv", "--label", "A"});
  REQUIRE(cl.plot.panels.size() == 3);
  CHECK(cl.plot.panels[0] == std::vector<std::string>{"x", "x_ref"});
  CHECK(cl.plot.panels[2] == std::vector<std::string>{"voltage", "current"});
  CHECK(cl.plot.files == std::vector<std::string>{"a.csv", "b.csv"});
  CHECK(cl.plot.labels == std::vector<std::string>{"A"});
}

TEST_CASE("each --hline goes to the panel named last before it") {
  const auto cl = parse({"--hline", "1", "--y", "x", "--hline", "2:two", "--panel", "theta", "--panel", "voltage", "--hline",
                         "12:12 V", "--hline", "-3.5"});
  REQUIRE(cl.plot.hlines.size() == 4);
  CHECK(cl.plot.hlines[0].first == 0);
  CHECK(cl.plot.hlines[1].first == 0);
  CHECK(cl.plot.hlines[1].second.label == "two");
  CHECK(cl.plot.hlines[2].first == 2);
  CHECK(cl.plot.hlines[2].second.y == 12);
  CHECK(cl.plot.hlines[2].second.label == "12 V");
  CHECK(cl.plot.hlines[3].first == 2);
  CHECK(cl.plot.hlines[3].second.y == -3.5);
}

TEST_CASE("--xy pairs, --size and --dpi") {
  const auto cl = parse({"--xy", "x,y", "--xy", "x_ref,y_ref", "--size", "640x480", "--dpi", "150"});
  REQUIRE(cl.plot.paths.size() == 2);
  CHECK(cl.plot.paths[1].x == "x_ref");
  CHECK(cl.plot.paths[1].y == "y_ref");
  CHECK(cl.output.page.width_px == 640);
  CHECK(cl.output.page.height_px == 480);
  CHECK(cl.output.page.dpi == 150);
}

TEST_CASE("the numbers of --size, --dpi and --hline at the ends of their ranges are taken") {
  const auto cl = parse({"--size", "100x20000", "--dpi", "2400", "--hline", "-1e300:low"});
  CHECK(cl.output.page.width_px == 100);
  CHECK(cl.output.page.height_px == 20000);
  CHECK(cl.output.page.dpi == 2400);
  CHECK(cl.plot.hlines.at(0).second.y == -1e300);
  CHECK(parse({"--dpi", "10"}).output.page.dpi == 10);
}

TEST_CASE("bad values are usage errors") {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--size", "640"}, {"--size", "ax480"}, {"--hline", "high"}, {"--xy", "x"}, {"--xy", "x,y,z"}, {"--y", "x,,y"},
           {"--size", "800xinf"}, {"--size", "nanx600"}, {"--size", "99x600"}, {"--size", "800x20001"}, {"--size", "1e400x600"},
           {"--dpi", "nan"}, {"--dpi", "0"}, {"--dpi", "-96"}, {"--dpi", "1e400"}, {"--dpi", "2401"}, {"--dpi", "inf"},
           {"--hline", "inf"}, {"--hline", "nan:limit"}, {"--hline", "1e999:big"}, {"--hline", ":label"}}) {
    INFO(args[0] << " " << args[1]);
    try {
      parse(args);
      FAIL("accepted");
    } catch (const rig::Error& e) {
      CHECK(e.code() == rig::Exit::usage);
    } catch (const CLI::ParseError& e) {
      // a flag's check failed in CLI11: a usage error too (run_program exits 2), naming the flag
      CHECK(std::string(e.what()).find(args[0]) != std::string::npos);
    }
  }
}

TEST_CASE("--format names the picture's format; an unknown one is a usage error") {
  CHECK(parse({"--format", "text"}).output.format == Picture::text);
  CHECK(parse({"--format", "png", "-o", "x.out"}).output.format == Picture::png);
  CHECK_FALSE(parse({"-o", "x.svg"}).output.format.has_value());
  try {
    (void)parse({"--format", "gif"});
    FAIL("no error");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::usage);
    CHECK(e.message() == "unknown --format 'gif': expected svg, png, pdf or text");
  }
}
