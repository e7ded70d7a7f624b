// The run's summary as JSON (--summary FILE).
#include <cmath>
#include <ostream>

#include "rig/sim/airsat_run.hpp"
#include "rig/sim/summary_document.hpp"

namespace rig::sim {

void write_summary(std::ostream& out, const RunSummary& s, const RunInputs& inputs) {
  io::Json j = summary_document("rig.sim-summary/1", "airsat", inputs);
  j["scenario"] = s.scenario;
  j["duration_s"] = s.duration_s;
  j["running_s"] = s.running_s;
  j["position_error_m"] = {{"max", s.max_position_error_m}, {"mean", s.mean_position_error_m}};
  j["heading_error_rad"] = {{"max", s.max_heading_error_rad}, {"mean", s.mean_heading_error_rad}};
  // a run that never settles has no settle time
  j["settle_time_s"] = s.settle_time_s ? io::Json(*s.settle_time_s) : io::Json(nullptr);
  // an unused tank lasts forever: null rather than infinity, which JSON cannot hold
  j["gas"] = {{"used_kg", s.gas_used_kg}, {"left_kg", s.gas_left_kg},
              {"time_left_s", std::isfinite(s.time_left_s) ? io::Json(s.time_left_s) : io::Json(nullptr)}};
  j["motor"] = {{"energy_J", s.motor_energy_J},
                {"max_voltage_V", s.max_motor_voltage_V},
                {"max_current_A", s.max_motor_current_A},
                {"max_torque_Nm", s.max_motor_torque_Nm},
                {"max_wheel_speed_rad_s", s.max_wheel_speed_rad_s}};
  j["saturation"] = {{"running_ticks", s.running_ticks},
                     {"valve_saturated_ticks", s.valve_saturated_ticks},
                     {"valve_below_min_ticks", s.valve_below_min_ticks},
                     {"motor_duty_capped_ticks", s.motor_duty_capped_ticks},
                     {"motor_voltage_limited_steps", s.motor_voltage_limited_steps},
                     {"motor_cutoff_ticks", s.motor_cutoff_ticks}};
  j["final_state"] = s.final_state;
  write_summary_document(out, j);
}

} // namespace rig::sim
