#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "rig/io/c_header.hpp"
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
  return {.comments = {},
          .provenance = {"gen-trajectory", {"line", "--to", "1,0"}},
          .shape = "line",
          .period_s = 0.5,
          .length_m = 1,
          .motion_time_s = 4,
          .limits = {.v_max = 0.5, .a_max = 0.25},
          .heading = {}};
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

TEST_CASE("header: guard, #defines of count and period, const float arrays, valid literals") {
  const auto s = samples();
  std::ostringstream out;
  ExportInfo i = info();
  i.name = "ref";
  write_c_header(s, out, i);
  const std::string h = out.str();
  CHECK(h.rfind("/* gen-trajectory 0.1.0 line --to 1,0 */\n", 0) == 0);
  CHECK(h.find("#ifndef REF_TRAJECTORY_H\n#define REF_TRAJECTORY_H\n") != std::string::npos);
  CHECK(h.find("#define REF_SAMPLES " + std::to_string(s.size()) + "\n") != std::string::npos);
  CHECK(h.find("#define REF_PERIOD_S 0.5f\n") != std::string::npos);
  CHECK(h.find("static const float ref_vx[REF_SAMPLES] = {") != std::string::npos);
  CHECK(h.find("static const float ref_alpha[REF_SAMPLES]") != std::string::npos);
  CHECK(h.find("#endif /* REF_TRAJECTORY_H */\n") == h.size() - 30);
  // "0f" would not be C: every literal has a point or an exponent
  CHECK(h.find(" 0f") == std::string::npos);
  CHECK(h.find(" 0.0f") != std::string::npos);
  for (const char* bad : {"9lives", "a b", "x-y", "_-"}) {
    CAPTURE(bad);
    i.name = bad;
    std::ostringstream o;
    CHECK_THROWS_AS(write_c_header(s, o, i), rig::Error);
  }
  // an empty name is the default, as lqi-gains's empty prefix is the plant's
  i.name = "";
  std::ostringstream dflt;
  write_c_header(s, dflt, i);
  CHECK(dflt.str().find("static const float traj_x[TRAJ_SAMPLES]") != std::string::npos);
}

TEST_CASE("header: the double variant, and a provenance that cannot end its comment early") {
  const auto s = samples();
  ExportInfo i = info();
  i.scalar = rig::io::CScalar::double_type;
  i.provenance = {"gen-trajectory", {"polyline", "a*/w.csv\n*/ int x;"}};
  std::ostringstream out;
  write_c_header(s, out, i);
  const std::string h = out.str();
  CHECK(h.find("static const double traj_t[TRAJ_SAMPLES] = {") != std::string::npos);
  CHECK(h.find("#define TRAJ_PERIOD_S 0.5\n") != std::string::npos);
  CHECK(h.find("f,") == std::string::npos);
  // the comment's only "*/" is its own end
  const std::string first = h.substr(0, h.find('\n'));
  CHECK(first.find("*/") == first.size() - 2);
  CHECK(h.find("*/ int x") == std::string::npos);
  i.name = "not an identifier";
  std::ostringstream bad;
  CHECK_THROWS_AS(write_c_header(s, bad, i), rig::Error);
  CHECK_THROWS_AS((void)rig::io::parse_c_scalar("half"), rig::Error);
}

TEST_CASE("c_literal: shortest text that reads back to the same float (f suffix) or double, seeded") {
  using rig::io::c_literal;
  using rig::io::CScalar;
  CHECK(c_literal(2, CScalar::float_type) == "2.0f");
  CHECK(c_literal(0.1, CScalar::float_type) == "0.1f");
  CHECK(c_literal(0.1, CScalar::double_type) == "0.1");
  CHECK(c_literal(-0.0, CScalar::double_type) == "-0.0");
  CHECK(c_literal(1e-5, CScalar::float_type) == "1e-05f");
  CHECK(c_literal(1e300, CScalar::double_type) == "1e+300");
  CHECK(c_literal(100, CScalar::float_type, 2) == "1e+02f");
  CHECK(c_literal(0.123456789, CScalar::double_type, 3) == "0.123");
  CHECK_THROWS_AS((void)c_literal(1e300, CScalar::float_type), rig::Error);
  CHECK_THROWS_AS((void)c_literal(std::nan(""), CScalar::double_type), rig::Error);
  CHECK_THROWS_AS((void)c_literal(INFINITY, CScalar::float_type), rig::Error);
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> mantissa(-10, 10);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int n = 0; n < 20000; ++n) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    const std::string d = c_literal(v, CScalar::double_type), f = c_literal(v, CScalar::float_type);
    CAPTURE(d);
    CAPTURE(f);
    REQUIRE(std::strtod(d.c_str(), nullptr) == v);
    REQUIRE(std::strtof(f.c_str(), nullptr) == static_cast<float>(v));
    REQUIRE(f.back() == 'f');
    REQUIRE(d.find_first_of(".e") != std::string::npos);
    // shortest: fmt's round-trip text, with at most ".0" added
    const std::string shortest = fmt::format("{}", v);
    REQUIRE(d.size() <= shortest.size() + 2);
  }
}
