// Runs that should stop: the model's envelope, divergence with the log ending on a whole line,
// settle times that never come, and counters that count real commands only.
#include <doctest/doctest.h>

#include <sstream>

#include <fmt/format.h>

#include "rig/sim/envelope.hpp"
#include "rig/sim/run_inputs.hpp"
#include "run_helpers.hpp"

using rig::test::run_sim;

namespace {

// a run that is expected to fail: its exception and what it wrote
struct Failed {
  rig::Exit code = rig::Exit::ok;
  std::string message, log;
};

Failed run_failing(const rigfw::LqiGains<double>& g, const std::string& csv, const rig::sim::Scenario& sc) {
  const rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  std::istringstream in(csv);
  rig::io::CsvReader reader(in, "ref.csv");
  const rig::sim::Reference ref(reader);
  std::ostringstream out;
  Failed f;
  try {
    rig::sim::run_airsat(m, g, sc, {}, ref, out, rig::io::Provenance{"test", {}});
  } catch (const rig::Error& e) {
    f.code = e.code();
    f.message = e.message();
  }
  f.log = out.str();
  return f;
}

rigfw::LqiGains<double> negated(rigfw::LqiGains<double> g) {
  for (auto& row : g.K_state)
    for (double& k : row) k = -k;
  for (auto& row : g.K_integral)
    for (double& k : row) k = -k;
  return g;
}

} // namespace

TEST_CASE("the envelope names the first quantity beyond it") {
  const rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  rig::sim::AirsatState s;
  CHECK(rig::sim::envelope_breach(m, s, 0.0).empty());
  CHECK(rig::sim::envelope_breach(m, s, m.envelope_position_error_m * 2).find("position error") == 0);
  // the position error counts only while tracking
  CHECK(rig::sim::envelope_breach(m, s, std::nullopt).empty());
  s.vx = s.vy = m.envelope_speed_m_s; // |v| = sqrt(2) times the limit
  CHECK(rig::sim::envelope_breach(m, s, std::nullopt).find("speed") == 0);
  s = {};
  s.omega = -1.01 * m.envelope_omega_rad_s;
  CHECK(rig::sim::envelope_breach(m, s, std::nullopt).find("rotation rate") == 0);
  s = {};
  s.wheel_rad_s = 1.01 * m.envelope_wheel_speed_rad_s;
  CHECK(rig::sim::envelope_breach(m, s, std::nullopt).find("wheel speed") == 0);
}

TEST_CASE("negated gains diverge: exit 1 with the time and the quantity, the log ends on a whole row") {
  // a hold of exact zeros would stay at the unstable equilibrium; the sine moves off it
  const auto f = run_failing(negated(rig::test::thesis_gains()), rig::test::thesis_sine_ref(), rig::sim::Scenario{});
  CHECK(f.code == rig::Exit::failed);
  CHECK(f.message.find("diverged at t = ") == 0);
  CHECK(f.message.find("exceeds the envelope's") != std::string::npos);
  REQUIRE(!f.log.empty());
  CHECK(f.log.back() == '\n');
  // the log reads back as a table and its last row is the one beyond the envelope
  std::istringstream back(f.log);
  const rig::io::Table t = rig::io::read_table(back, "run.csv");
  REQUIRE(t.rows() > 0);
  const rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  const auto col = [&](const char* name) { return t.data[*t.find(name)].back(); };
  const bool beyond = col("e_pos") > m.envelope_position_error_m || std::hypot(col("vx"), col("vy")) > m.envelope_speed_m_s ||
                      std::abs(col("omega")) > m.envelope_omega_rad_s || std::abs(col("wheel_speed")) > m.envelope_wheel_speed_rad_s;
  CHECK(beyond);
  CHECK(f.message.find(fmt::format("t = {} s", col("t"))) != std::string::npos);
}

TEST_CASE("the tracked runs of the thesis stay inside the envelope") {
  CHECK(run_sim(rig::test::thesis_gains(), rig::test::thesis_sine_ref(), rig::sim::Scenario{}).summary.final_state == "idle");
  CHECK(run_sim(rig::test::thesis_gains(), rig::test::hold_zero(60), rig::sim::load_scenario("chapter7")).summary.final_state == "idle");
}

TEST_CASE("settle time: a run that never settles has none") {
  // the sine on chapter 4's model settles (the DEC driver's minimum speed keeps a 0.02 rad/s
  // heading cycle of about 2 degrees, outside the default 1-degree band: chapter 7)
  const auto ok = run_sim(rig::test::thesis_gains(), rig::test::thesis_sine_ref(), rig::sim::load_scenario("chapter4-model"));
  REQUIRE(ok.summary.settle_time_s.has_value());
  CHECK(*ok.summary.settle_time_s <= ok.summary.running_s);
  // a band no run can meet
  rig::sim::RunOptions o;
  o.settle_position_m = 1e-15;
  const auto never = run_sim(rig::test::thesis_gains(), rig::test::thesis_sine_ref(), rig::sim::Scenario{}, o);
  CHECK_FALSE(never.summary.settle_time_s.has_value());
  std::ostringstream json;
  rig::sim::write_summary(json, never.summary, rig::sim::RunInputs({"sim-run", {}}, {}, {"model"}));
  CHECK(json.str().find("\"settle_time_s\": null") != std::string::npos);
  // no RUNNING at all (the board is never started): none either
  rig::sim::Scenario idle;
  idle.actuation = false;
  CHECK_FALSE(run_sim(rig::test::thesis_gains(), rig::test::hold_zero(1), idle).summary.settle_time_s.has_value());
}

TEST_CASE("a pure rotation commands no valve, so none is counted below its minimum") {
  const auto r = run_sim(rig::test::thesis_gains(), rig::test::rotation_ref(), rig::sim::Scenario{});
  CHECK(r.summary.running_ticks > 0);
  CHECK(r.summary.valve_below_min_ticks == 0);
  // residue of 1e-28 in the gains (as older lqi-gains wrote it) makes no counted command
  auto g = rig::test::thesis_gains();
  g.K_state[0][2] = g.K_state[1][2] = 1e-28;
  g.K_state[0][5] = g.K_state[1][5] = -1e-28;
  const auto residue = run_sim(g, rig::test::rotation_ref(), rig::sim::Scenario{});
  CHECK(residue.summary.valve_below_min_ticks == 0);
  // while a translation does command valves and counts some below their minimum
  const auto sine = run_sim(rig::test::thesis_gains(), rig::test::thesis_sine_ref(), rig::sim::Scenario{});
  CHECK(sine.summary.valve_below_min_ticks > 0);
}
