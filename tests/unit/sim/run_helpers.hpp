#pragma once
// Shared by the sim tests: run sim-run airsat in-process and read its log back as a table.
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "rig/control/design.hpp"
#include "rig/io/data.hpp"
#include "rig/io/csv.hpp"
#include "rig/sim/airsat_model.hpp"
#include "rig/sim/airsat_run.hpp"
#include "rig/sim/gains.hpp"
#include "rig/sim/reference.hpp"
#include "rig/sim/scenario.hpp"
#include "rig/traj/generate.hpp"

namespace rig::test {

inline std::string fixture(const std::string& name) { return std::string(RIG_SIM_FIXTURES) + "/" + name; }

struct SimResult {
  sim::RunSummary summary;
  io::Table log;
  [[nodiscard]] const std::vector<double>& col(const std::string& name) const { return log.data[*log.find(name)]; }
};

//! Gains as lqi-gains designs them: the design document `design` (a name in share/rig, or JSON
//! text starting with '{'), solved by the control library and read back through rig.gains/1.
//! `integral_scale` replaces the document's (lqi-gains design --integral-scale).
inline rigfw::LqiGains<double> designed_gains(const std::string& design, std::optional<double> integral_scale = {}) {
  const io::Document doc = design.front() == '{' ? io::parse_json(design, "design.json")
                                                 : io::load_json(io::find_data(design, io::DataKind::design).string());
  control::Design d = control::read_design(doc);
  if (integral_scale) d.integral_scale = *integral_scale;
  const control::Gains g = control::design_gains(d);
  const std::string text = control::gains_json(g, "test").dump();
  return sim::read_gains(io::parse_json(text, "gains.json"), 0.01);
}

//! The thesis's sine-case design (share/rig/airsat-lqi.json: Appendix A's weights).
//! With `integral_scale` 1e-4 they are what the thesis's board ran (Appendix A line 271).
inline rigfw::LqiGains<double> thesis_gains(double integral_scale = 1.0) { return designed_gains("airsat-lqi", integral_scale); }

//! The weights Appendix A gives for holding zero (share/rig/airsat-lqi-hold.json, lines 260-262),
//! the reading of chapter 7's zero-heading hold; `integral_scale` as in thesis_gains.
inline rigfw::LqiGains<double> thesis_hold_gains(double integral_scale = 1.0) { return designed_gains("airsat-lqi-hold", integral_scale); }

//! The experimental tests' design (Table 7.1: Q = 1/eps^2, R = 1/max^2), with epsilon_theta
//! = 1 rad as the table prints it, or `eps_theta_rad` (7.2.1's text reads 1 degree).
inline rigfw::LqiGains<double> table71_gains(double eps_theta_rad = 1.0) {
  return designed_gains(fmt::format(R"({{"schema": "rig.design/1", "name": "airsat-table-7.1", "plant": "airsat",
    "integrate": ["x", "y", "theta"],
    "weights": {{"Q": [625, 625, {}, 62500, 62500, 100, 625, 625, 0.0001], "R_max": [0.16, 0.16, 0.15]}},
    "dt": null, "integral_scale": 1}})", 1.0 / (eps_theta_rad * eps_theta_rad)));
}

inline SimResult run_sim(const sim::AirsatModel& m, const rigfw::LqiGains<double>& g, const std::string& ref_csv, const sim::Scenario& sc,
                         sim::RunOptions opt = {}) {
  std::istringstream in(ref_csv);
  io::CsvReader reader(in, "ref.csv");
  const sim::Reference ref(reader);
  std::ostringstream out;
  SimResult r;
  r.summary = sim::run_airsat(m, g, sc, opt, ref, out, rig::io::Provenance{"test", {}});
  std::istringstream back(out.str());
  r.log = io::read_table(back, "run.csv");
  return r;
}

//! The same on share/rig/airsat.json.
inline SimResult run_sim(const rigfw::LqiGains<double>& g, const std::string& ref_csv, const sim::Scenario& sc, sim::RunOptions opt = {}) {
  return run_sim(sim::load_airsat_model("airsat"), g, ref_csv, sc, opt);
}

inline std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

//! A reference as gen-trajectory writes it, generated in-process by the traj library.
inline std::string generated(const traj::GenTrajectoryOptions& o) {
  std::istringstream in;
  std::ostringstream out;
  traj::generate(o, in, "-", out, rig::io::Provenance{"test", {}});
  return out.str();
}

//! The thesis's sine (4.2.4, Table 4.2): gen-trajectory sine --a1 0.1 --a2 0.5 --omega 0.1
//! --t-end 25 --vmax 0.06 --amax 0.002 --dt 0.1 --duration 100 (heading along the tangent, Fig. 4.19).
inline std::string thesis_sine_ref() {
  traj::GenTrajectoryOptions o;
  o.shape = traj::Shape::sine;
  o.a1 = 0.1;
  o.a2 = 0.5;
  o.omega = 0.1;
  o.t_end = 25;
  o.limits.v_max = 0.06;
  o.limits.a_max = 0.002;
  o.period_s = 0.1;
  o.duration_s = 100;
  return generated(o);
}

//! The 30-degree rotation of 7.2.1: gen-trajectory rotate --angle pi/6 --omega-max 0.075
//! --alpha-max 0.015 --duration 60.
inline std::string rotation_ref() {
  traj::GenTrajectoryOptions o;
  o.shape = traj::Shape::rotate;
  o.angle_rad = 0.5235987755982988;
  o.heading.omega_max = 0.075;
  o.heading.alpha_max = 0.015;
  o.period_s = 0.1;
  o.duration_s = 60;
  return generated(o);
}

//! A reference holding zero pose for `seconds`.
inline std::string hold_zero(double seconds) {
  std::string s = "t,x,y,theta,vx,vy,omega\n";
  for (int i = 0; i * 0.1 <= seconds + 1e-9; ++i) s += std::to_string(i * 0.1) + ",0,0,0,0,0,0\n";
  return s;
}

} // namespace rig::test
