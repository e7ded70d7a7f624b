#pragma once
// sim-run airsat: the plant integrated with fixed-step RK4, valve PWM edges integrated where they
// fall, and the board's own code (firmware/airsat) ticking at its control rate in the loop.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "rig/io/streams.hpp"
#include "rig/sim/airsat_model.hpp"
#include "rig/sim/reference.hpp"
#include "rig/sim/scenario.hpp"
#include "airsat/lqi.hpp"

namespace rig::sim {

class RunInputs; // what the run was given (run_inputs.hpp), recorded in its summary

struct RunOptions {
  double dt_s = 1e-3;            //!< physics step; must divide the control period
  std::uint64_t seed = 1;        //!< sensor noise and random forces
  int precision = 0;             //!< CSV significant digits (0: shortest round trip)
  int log_every = 1;             //!< a log row every this many control ticks
  double settle_position_m = 0.005;
  double settle_heading_rad = 0.017453292519943295;
  double max_time_s = 3600;      //!< a run that would simulate longer is refused before it starts
  std::optional<bool> cutoff;    //!< overrides the scenario's board.cutoff
};

//! What a run did (written by --summary as "rig.sim-summary/1").
struct RunSummary {
  std::string scenario;
  double duration_s = 0, running_s = 0;
  double max_position_error_m = 0, mean_position_error_m = 0;
  double max_heading_error_rad = 0, mean_heading_error_rad = 0;
  std::optional<double> settle_time_s; //!< time into the run after which both errors stay in their bands; none if they never do
  double gas_used_kg = 0, gas_left_kg = 0, time_left_s = 0;
  double motor_energy_J = 0;     //!< electrical energy drawn by the motor
  double max_motor_voltage_V = 0, max_motor_current_A = 0, max_motor_torque_Nm = 0, max_wheel_speed_rad_s = 0;
  std::uint64_t running_ticks = 0;
  std::uint64_t valve_saturated_ticks = 0;   //!< a valve commanded at 100 %
  std::uint64_t valve_below_min_ticks = 0;   //!< a valve commanded below its minimum opening (under half a PWM count is no command)
  std::uint64_t motor_duty_capped_ticks = 0; //!< wheel command at the 50 % duty cap
  std::uint64_t motor_voltage_limited_steps = 0; //!< physics steps with the driver at its supply voltage
  std::uint64_t motor_cutoff_ticks = 0;      //!< RUNNING ticks with the motor disabled by the cut-off
  std::string final_state;
};

//! The board's serial line to a host outside the run (sim-run airsat --serve), called around each
//! board tick: the host's bytes go in before it, what the board wrote goes out after it.
class BoardLink {
 public:
  //! Before the tick at emulated time `t_s`: appends the host's bytes to `in`. `board_waits` is true
  //! when only a line can change the board (IDLE or EMERGENCY) and it has none. False ends the run
  //! before this tick.
  virtual bool before_tick(double t_s, bool board_waits, std::string& in) = 0;
  //! After the tick: the bytes the board wrote (then cleared by the caller).
  virtual void after_tick(const std::string& out) = 0;

 protected:
  ~BoardLink() = default;
};

//! Runs the Airsat simulation on a reference read whole beforehand; writes the log to `out` and
//! returns the summary. Too long a run fails before the first byte (65); a run that leaves the
//! model's envelope or stops being finite fails (1) after its log, up to that tick, is written.
//! With a `link`, the board's serial line is the link's: the run lasts until the link ends it or
//! options.max_time_s, and the log and summary end at the last tick run.
RunSummary run_airsat(const AirsatModel& model, const rigfw::LqiGains<double>& gains, const Scenario& scenario,
                      const RunOptions& options, const Reference& reference, std::ostream& out, const io::Provenance& provenance,
                      BoardLink* link = nullptr);

//! Writes a summary as JSON.
void write_summary(std::ostream& out, const RunSummary& s, const RunInputs& inputs);

} // namespace rig::sim
