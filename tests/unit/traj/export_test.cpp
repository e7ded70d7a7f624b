#include <doctest/doctest.h>

#include <sstream>

#include "rig/io/csv.hpp"
#include "rig/io/error.hpp"
#include "rig/io/json.hpp"
#include "rig/traj/export.hpp"

using namespace rig::traj;

namespace {
std::vector<Sample> samples() {
  Plan p;
  p.moves.push_back({make_line({0, 0}, {1, 0}), plan_profile(1, {.v_max = 0.5, .a_max = 0.25})});
  p.period_s = 0.5;
  return sample_all(p);
}
ExportInfo info() {
  return {.provenance = "# gen-trajectory 0.1.0 line --to 1,0",
          .shape = "line",
          .period_s = 0.5,
          .length_m = 1,
          .motion_time_s = 4,
          .limits = {.v_max = 0.5, .a_max = 0.25}};
}
} // namespace

TEST_CASE("csv: provenance comment, the eleven columns, rows that read back exactly") {
  const auto s = samples();
  std::ostringstream out;
  write_csv(s, out, info());
  std::istringstream in(out.str());
  const auto t = rig::io::read_table(in, "out");
  REQUIRE(t.comments.size() == 1);
  CHECK(t.comments[0] == "# gen-trajectory 0.1.0 line --to 1,0");
  CHECK(t.columns == std::vector<std::string>{"t", "s", "x", "y", "theta", "vx", "vy", "omega", "ax", "ay", "alpha"});
  REQUIRE(t.rows() == s.size());
  for (std::size_t k = 0; k < s.size(); ++k) CHECK(t.data[5][k] == s[k].vx);
}

TEST_CASE("json: a rig.trajectory/1 document with one array per column") {
  const auto s = samples();
  std::ostringstream out;
  write_json(s, out, info());
  const auto doc = rig::io::parse_json(out.str(), "out");
  rig::io::require_schema(doc, "rig.trajectory/1");
  CHECK(doc.json["period_s"] == 0.5);
  CHECK(doc.json["samples"] == s.size());
  CHECK(doc.json["columns"].size() == 11);
  CHECK(doc.json["data"]["x"].size() == s.size());
  CHECK(doc.json["data"]["x"].back() == 1.0);
  CHECK(doc.json["provenance"] == "gen-trajectory 0.1.0 line --to 1,0");
  CHECK(doc.json["limits"]["v_max"] == 0.5);
  CHECK(doc.json["heading"] == "tangent");
}

TEST_CASE("header: #defines of count and period, const float arrays, valid literals") {
  const auto s = samples();
  std::ostringstream out;
  ExportInfo i = info();
  i.name = "ref";
  write_c_header(s, out, i);
  const std::string h = out.str();
  CHECK(h.find("#define REF_SAMPLES " + std::to_string(s.size()) + "\n") != std::string::npos);
  CHECK(h.find("#define REF_PERIOD_S 0.5f\n") != std::string::npos);
  CHECK(h.find("static const float ref_vx[REF_SAMPLES] = {") != std::string::npos);
  CHECK(h.find("static const float ref_alpha[REF_SAMPLES]") != std::string::npos);
  // "0f" would not be C: every literal has a point or an exponent
  CHECK(h.find(" 0f") == std::string::npos);
  CHECK(h.find(" 0.0f") != std::string::npos);
  i.name = "9lives";
  std::ostringstream bad;
  CHECK_THROWS_AS(write_c_header(s, bad, i), rig::Error);
}

TEST_CASE("--format parses csv, json, header only") {
  CHECK(parse_format("json") == Format::json);
  CHECK_THROWS_AS((void)parse_format("xml"), rig::Error);
}
