// Output formats of gen-trajectory: CSV (doc/design.md data contract), rig.trajectory/1 JSON, and a
// C header of const float arrays for the boards (thesis 5.1.1), in the style of rig/io/c_header.hpp.
#include <cstdlib>
#include <ostream>

#include <fmt/format.h>

#include "rig/io/c_header.hpp"
#include "rig/io/csv.hpp"
#include "rig/io/error.hpp"
#include "rig/io/json.hpp"
#include "rig/io/json_writer.hpp"
#include "rig/traj/export.hpp"

namespace rig::traj {

namespace {

void write_preamble(io::CsvWriter& w, const ExportInfo& info) {
  w.comments(info.comments, info.provenance);
  std::vector<std::string> names(sample_columns.begin(), sample_columns.end());
  w.header(names);
}

} // namespace

void write_csv(Sampler& sampler, std::ostream& out, const ExportInfo& info) {
  // every check of the input is done before the first sample, so a small hold suffices
  io::CsvWriter w(out, io::CsvWriter::Options{.precision = info.precision, .hold_bytes = 1u << 20});
  write_preamble(w, info);
  Sample s;
  while (sampler.next(s)) w.row(s.values());
  w.finish();
}

void write_csv(std::span<const Sample> samples, std::ostream& out, const ExportInfo& info) {
  io::CsvWriter w(out, io::CsvWriter::Options{.precision = info.precision});
  write_preamble(w, info);
  for (const Sample& s : samples) w.row(s.values());
  w.finish();
}

void write_json(std::span<const Sample> samples, std::ostream& out, const ExportInfo& info) {
  io::Json doc = io::Json::object();
  doc["schema"] = "rig.trajectory/1";
  doc["provenance"] = info.provenance.text();
  doc["shape"] = info.shape;
  doc["period_s"] = info.period_s;
  doc["samples"] = samples.size();
  doc["length_m"] = info.length_m;
  doc["motion_time_s"] = info.motion_time_s;
  const ProfileLimits& l = info.limits;
  doc["limits"] = {{"v_max", l.v_max}, {"a_max", l.a_max}, {"v_start", l.v_start}, {"v_end", l.v_end}};
  if (l.j_max > 0) doc["limits"]["j_max"] = l.j_max;
  doc["heading"] = heading_text(info.heading);
  doc["columns"] = io::Json(std::vector<std::string>(sample_columns.begin(), sample_columns.end()));
  // one array per column, keyed by its name
  io::Json data = io::Json::object();
  for (std::size_t c = 0; c < sample_columns.size(); ++c) {
    io::Json col = io::Json::array();
    col.get_ref<io::Json::array_t&>().reserve(samples.size());
    for (const Sample& s : samples) col.push_back(io::round_digits(s.values()[c], info.precision));
    data[std::string(sample_columns[c])] = std::move(col);
  }
  doc["data"] = std::move(data);
  // members in alphabetical order, every sample on its own line, as the document has always been written
  io::write_json(out, io::OrderedJson(doc), io::JsonLayout::expanded);
}

void write_c_header(std::span<const Sample> samples, std::ostream& out, const ExportInfo& info) {
  io::CHeader h(info.name.empty() ? "traj" : info.name, "trajectory", info.scalar, info.precision, "--name");
  h.comment(info.provenance.text());
  h.comment(fmt::format("reference trajectory: shape {}, length {} m, motion {} s; columns in SI, world frame", info.shape,
                        info.length_m, info.motion_time_s));
  const std::string size = h.count("SAMPLES", static_cast<long long>(samples.size()));
  h.scalar("PERIOD_S", info.period_s);
  // one array per column
  std::vector<double> column(samples.size());
  for (std::size_t c = 0; c < sample_columns.size(); ++c) {
    for (std::size_t k = 0; k < samples.size(); ++k) column[k] = samples[k].values()[c];
    h.array(sample_columns[c], column, size);
  }
  out << h.finish();
  out.flush();
  if (!out) fail_io("cannot write the output");
}

} // namespace rig::traj
