// The joint run's summary as JSON (sim-run joint --summary FILE): the measured figures beside
// the paper's (section 3: settling about 188 ms in a 2 % band, 98 % rise about 37 ms).
#include <ostream>

#include "rig/sim/joint_run.hpp"
#include "rig/sim/step_response.hpp"
#include "rig/sim/summary_document.hpp"

namespace rig::sim {

void write_joint_summary(std::ostream& out, const JointSummary& s, const RunInputs& inputs) {
  const auto or_null = [](const std::optional<double>& v) { return v ? io::Json(*v) : io::Json(nullptr); };
  io::Json j = summary_document("rig.joint-summary/1", "joint", inputs);
  j["model"] = s.model;
  j["inertia_kgm2"] = s.inertia_kgm2;
  j["release_angle_rad"] = s.release_angle_rad;
  j["final_angle_rad"] = s.final_angle_rad;
  j["duration_s"] = s.duration_s;
  j["settle_band"] = settle_band_2pc;
  j["settle_time_s"] = s.settle_time_s;
  j["paper_settle_time_s"] = s.paper_settle_time_s;
  j["rise_fraction"] = rise_fraction_98pc;
  // a run too short to reach 98 % of its travel has no rise time
  j["rise_time_s"] = or_null(s.rise_time_s);
  j["paper_rise_time_s"] = s.paper_rise_time_s;
  j["overshoot"] = s.overshoot;
  j["at_rest_s"] = or_null(s.at_rest_s);
  j["stops"] = s.stops;
  io::Json columns = io::Json::array();
  for (const auto& c : s.columns) columns.push_back({{"name", c.name}, {"unit", c.unit}});
  j["columns"] = columns;
  write_summary_document(out, j);
}

} // namespace rig::sim
