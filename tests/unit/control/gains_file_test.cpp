// The rig.gains/1 document has one owner: what lqi-gains writes, control::read_gains and the
// simulator's loader (through it) read back unchanged.
#include <algorithm>
#include <sstream>
#include <string>

#include <doctest/doctest.h>
#include <fmt/format.h>

#include "rig/control/design.hpp"
#include "rig/io/data.hpp"
#include "rig/io/json.hpp"
#include "rig/io/json_writer.hpp"
#include "rig/sim/gains.hpp"

using namespace rig::control;
namespace io = rig::io;

namespace {

Gains designed(const char* name) { return design_gains(read_design(io::load_json(io::find_data(name, io::DataKind::design).string()))); }

// the text lqi-gains design writes for g (run_design: gains_json, the design's name, the writer)
std::string written(const Gains& g, int precision = 0) {
  io::OrderedJson doc = gains_json(g, "lqi-gains test");
  doc["design"] = "airsat-lqi";
  io::round_numbers(doc, precision);
  std::ostringstream out;
  io::write_json(out, doc);
  return out.str();
}

std::string error_of(const std::string& text) {
  try {
    (void)read_gains(io::parse_json(text, "g.json"));
  } catch (const rig::Error& e) {
    return e.diagnostic("prog");
  }
  return {};
}

} // namespace

TEST_CASE("gains: written by lqi-gains, read back by control and by the simulator, equal") {
  for (const char* name : {"airsat-lqi", "joint1-lqi", "joint2-lqi"}) {
    CAPTURE(name);
    const Gains g = designed(name);
    const Gains r = read_gains(io::parse_json(written(g), "g.json"));
    CHECK(r.plant == g.plant);
    CHECK(r.method == g.method);
    CHECK(r.solution.method == g.solution.method);
    CHECK(r.dt_s == g.dt_s);
    CHECK(r.states == g.states);
    CHECK(r.inputs == g.inputs);
    CHECK(r.integrated == g.integrated);
    CHECK(r.K_state == without_negligible(g.K_state));
    CHECK(r.K_integral == without_negligible(g.K_integral));
    CHECK(r.solution.K == without_negligible(g.solution.K));
    CHECK(r.solution.X == g.solution.X);
    CHECK(r.solution.poles == g.solution.poles);
    CHECK(r.board_loop_poles == g.board_loop_poles);
    REQUIRE(r.board_rates.size() == g.board_rates.size());
    for (std::size_t i = 0; i < g.board_rates.size(); ++i) {
      CHECK(r.board_rates[i].state == g.board_rates[i].state);
      CHECK(r.board_rates[i].of == g.board_rates[i].of);
    }
    CHECK(r.solution.residual == g.solution.residual);
    CHECK(r.solution.iterations == g.solution.iterations);
    CHECK(r.solution.refinements == g.solution.refinements);
    CHECK(r.integral_scale == g.integral_scale);
    CHECK(r.A == g.A);
    CHECK(r.B == g.B);
    CHECK(r.Q == g.Q);
    CHECK(r.R == g.R);
  }
  // the simulator's board reads the same numbers
  const Gains g = designed("airsat-lqi");
  const auto board = rig::sim::read_gains(io::parse_json(written(g), "g.json"), g.dt_s.value_or(0.01));
  const Eigen::MatrixXd ks = without_negligible(g.K_state), ki = without_negligible(g.K_integral);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 6; ++c) CHECK(board.K_state[r][c] == ks(r, c));
    for (int c = 0; c < 3; ++c) CHECK(board.K_integral[r][c] == ki(r, c));
  }
}

TEST_CASE("gains: a duplicate or unknown key is refused at its line:col") {
  const std::string text = written(designed("airsat-lqi"));
  // "plant" is on line 3, after two spaces
  std::string dup = text;
  dup.insert(dup.find("  \"method\""), "  \"plant\": \"other\",\n");
  CHECK(error_of(dup) == "prog: g.json:4:3: /: duplicate key \"plant\": it was given at 3:3 already");
  std::string unknown = text;
  unknown.replace(unknown.find("\"integral_scale\""), 16, "\"integral_scal\"");
  const std::string d = error_of(unknown);
  CHECK(d.find("prog: g.json:") == 0);
  CHECK(d.find(": /: unknown key \"integral_scal\": did you mean \"integral_scale\"?") != std::string::npos);
  // its line is the line the key is on
  const auto line = 1 + std::count(unknown.begin(), unknown.begin() + static_cast<long>(unknown.find("\"integral_scal\"")), '\n');
  CHECK(d.find(fmt::format("g.json:{}:3:", line)) != std::string::npos);
}
