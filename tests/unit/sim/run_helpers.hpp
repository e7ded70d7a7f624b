#pragma once
// Shared by the sim tests: run sim-run airsat in-process and read its log back as a table.
#include <fstream>
#include <sstream>
#include <string>

#include "rig/io/csv.hpp"
#include "rig/sim/airsat_model.hpp"
#include "rig/sim/airsat_run.hpp"
#include "rig/sim/gains.hpp"
#include "rig/sim/scenario.hpp"

namespace rig::test {

inline std::string fixture(const std::string& name) { return std::string(RIG_SIM_FIXTURES) + "/" + name; }

struct SimResult {
  sim::RunSummary summary;
  io::Table log;
  [[nodiscard]] const std::vector<double>& col(const std::string& name) const { return log.data[*log.find(name)]; }
};

inline SimResult run_sim(const std::string& gains, const std::string& ref_csv, const sim::Scenario& sc, sim::RunOptions opt = {}) {
  const sim::AirsatModel m = sim::load_airsat_model("airsat");
  const auto g = sim::load_gains(fixture(gains), m.control_period_s);
  std::istringstream in(ref_csv);
  io::CsvReader reader(in, "ref.csv");
  std::ostringstream out;
  SimResult r;
  r.summary = sim::run_airsat(m, g, sc, opt, reader, out, "# test");
  std::istringstream back(out.str());
  r.log = io::read_table(back, "run.csv");
  return r;
}

inline std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

//! A reference holding zero pose for `seconds`.
inline std::string hold_zero(double seconds) {
  std::string s = "t,x,y,theta,vx,vy,omega\n";
  for (int i = 0; i * 0.1 <= seconds + 1e-9; ++i) s += std::to_string(i * 0.1) + ",0,0,0,0,0,0\n";
  return s;
}

} // namespace rig::test
