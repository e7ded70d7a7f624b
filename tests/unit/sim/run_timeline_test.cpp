// The run's time line: ticks times the period, the same end for equivalent inputs, the last
// sample commanded, t_ref on the reference's own axis, and the --max-time bound.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "rig/sim/run_timeline.hpp"
#include "run_helpers.hpp"

using rig::test::run_sim;

namespace {

// gen-trajectory hold --duration d, in-process
std::string hold_ref(double duration_s) {
  rig::traj::GenTrajectoryOptions o;
  o.shape = rig::traj::Shape::hold;
  o.duration_s = duration_s;
  return rig::test::generated(o);
}

rig::sim::Reference read(const std::string& csv) {
  std::istringstream in(csv);
  rig::io::CsvReader reader(in, "ref.csv");
  return rig::sim::Reference(reader);
}

} // namespace

TEST_CASE("holds of several durations all end alike, with their last sample commanded") {
  const auto gains = rig::test::thesis_gains();
  for (const double d : {1.0, 5.0, 7.0, 20.0, 33.3, 96.96}) {
    CAPTURE(d);
    const std::string csv = hold_ref(d);
    const auto ref = read(csv);
    const auto r = run_sim(gains, csv, rig::sim::Scenario{});
    CHECK(r.summary.final_state == "idle");
    // every sample from the first row to the last, one per tick
    CHECK(r.summary.running_ticks == static_cast<std::uint64_t>(ref.ticks(0.01)));
    CHECK(r.summary.running_ticks == static_cast<std::uint64_t>(std::llround(ref.duration_s() / 0.01)) + 1);
    // the last RUNNING row commands the reference's last t, then COMPLETE, then IDLE
    const auto& state = r.col("state");
    const auto& t_ref = r.col("t_ref");
    const std::size_t n = state.size();
    REQUIRE(n >= 3);
    CHECK(state[n - 1] == 0.0);
    CHECK(state[n - 2] == 3.0);
    CHECK(state[n - 3] == 2.0);
    CHECK(t_ref[n - 3] == doctest::Approx(ref.t0_s() + ref.duration_s()).epsilon(1e-12));
  }
}

TEST_CASE("every logged t is its tick times the period, not a sum") {
  rig::sim::RunOptions o;
  o.log_every = 7;
  const auto r = run_sim(rig::test::thesis_gains(), hold_ref(50), rig::sim::Scenario{}, o);
  const auto& t = r.col("t");
  for (std::size_t i = 0; i + 1 < t.size(); ++i) CHECK(t[i] == static_cast<double>(i * 7) * 0.01);
  // the last row is the end tick, logged whatever --log-every says
  CHECK(t.back() == doctest::Approx(3.0 + 50.0 + 0.02).epsilon(1e-15));
}

TEST_CASE("a reference on t = 5..6 runs from RUNNING on, and t_ref is the reference's own t") {
  std::string csv = "t,x,y,theta,vx,vy,omega\n";
  for (int i = 0; i <= 10; ++i) csv += fmt::format("{},{},0,0,0,0,0\n", 5 + 0.1 * i, 0.001 * i);
  const auto r = run_sim(rig::test::thesis_gains(), csv, rig::sim::Scenario{});
  const auto& state = r.col("state");
  const auto& t = r.col("t");
  const auto& t_ref = r.col("t_ref");
  const auto& x_ref = r.col("x_ref");
  double first = -1, last = -1, first_t = -1;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state[i] != 2.0) continue;
    if (first < 0) {
      first = t_ref[i];
      first_t = t[i];
    }
    last = t_ref[i];
    // the sample in x_ref is the reference at t_ref
    CHECK(x_ref[i] == doctest::Approx(0.01 * (t_ref[i] - 5.0)).epsilon(1e-9).scale(1e-12));
  }
  CHECK(first_t == doctest::Approx(3.0)); // RUNNING after the 3 s countdown
  CHECK(first == 5.0);
  CHECK(last == doctest::Approx(6.0).epsilon(1e-15));
  CHECK(r.summary.running_ticks == 101);
}

TEST_CASE("the time line: start, countdown, samples, COMPLETE, IDLE, hold") {
  const rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  rig::sim::Scenario sc;
  sc.start_s = 0.5;
  sc.hold_s = 2;
  const auto tl = rig::sim::plan_run(m, sc, read(hold_ref(5)), 3600);
  CHECK(tl.start_tick == 50);
  CHECK(tl.running_tick == 50 + 300);
  CHECK(tl.reference_ticks == 501);
  CHECK(tl.end_tick == 350 + 501 + 1 + 200);
  // a start between ticks goes out at the next one
  sc.start_s = 0.125;
  CHECK(rig::sim::plan_run(m, sc, read(hold_ref(5)), 3600).start_tick == 13);
}

TEST_CASE("--max-time: a longer run is refused before anything is written, naming the flag") {
  const rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  rig::sim::Scenario sc;
  sc.hold_s = 1e12;
  std::istringstream in(hold_ref(1));
  rig::io::CsvReader reader(in, "ref.csv");
  const rig::sim::Reference ref(reader);
  std::ostringstream out;
  try {
    rig::sim::run_airsat(m, rig::test::thesis_gains(), sc, {}, ref, out, rig::io::Provenance{"test", {}});
    FAIL("a 1e12 s hold ran");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::data);
    CHECK(e.message().find("--max-time") != std::string::npos);
    CHECK(e.message().find("hold_s 1e+12 s") != std::string::npos);
  }
  CHECK(out.str().empty());
  // the bound is the flag's: 3 + 10 + 0.02 s fits in 14 s, not in 13 s
  rig::sim::RunOptions o;
  o.max_time_s = 13;
  CHECK_THROWS_AS(run_sim(rig::test::thesis_gains(), hold_ref(10), rig::sim::Scenario{}, o), rig::Error);
  o.max_time_s = 14;
  CHECK(run_sim(rig::test::thesis_gains(), hold_ref(10), rig::sim::Scenario{}, o).summary.duration_s == doctest::Approx(13.02));
}
