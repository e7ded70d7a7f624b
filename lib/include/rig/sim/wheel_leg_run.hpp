#pragma once
// sim-run wheel-leg: the wheel-legged robot (wheel_leg_plant.hpp) on the generic loop
// (rig/sim/loop.hpp), with its boards' own code in it: per leg two spring-joint boards
// (firmware/joint), one hip/wheel board (firmware/hip), and the main board (firmware/mainboard)
// that turns the robot's command into the legs' references, carried to them and their states back
// over the leg bus with its latency. The command is a path to track (section 2.6: a line by two
// points, an arc by three), a body twist table (t, v, vn, omega) driven as given, or a pose
// trajectory (gen-trajectory's t, x, y, theta, vx, vy, omega) followed by the main board's pose tracker.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rig/io/csv.hpp"
#include "rig/io/streams.hpp"
#include "rig/kin/body.hpp"
#include "rig/sim/reference.hpp"
#include "rig/sim/wheel_leg_model.hpp"
#include "rig/sim/wheel_leg_scenario.hpp"

namespace rig::sim {

class RunInputs; // what the run was given (run_inputs.hpp), recorded in its summary

//! A body-twist table (t, v, vn, omega; body frame), read whole and checked before a run; the
//! twist between rows is linear in t, and the robot is commanded to stop after the last row.
class WheelLegTwistTable {
 public:
  //! Reads every row (columns by name, numbers, t strictly increasing); an empty table is a data error.
  explicit WheelLegTwistTable(io::CsvReader& reader);
  //! The twist `t_s` after the first row (the last row's past the end).
  [[nodiscard]] kin::Twist at(double t_s) const;
  [[nodiscard]] double duration_s() const { return t_.back() - t_.front(); }
  [[nodiscard]] const std::vector<std::string>& comments() const { return comments_; }

 private:
  std::vector<double> t_;
  std::vector<kin::Twist> twist_;
  std::vector<std::string> comments_;
};

//! What the robot is told to do.
struct WheelLegCommand {
  enum class Kind { twist, line, arc, trajectory } kind = Kind::twist;
  std::vector<Eigen::Vector2d> points;        //!< line: from, to; arc: start, through, end (world, m)
  const WheelLegTwistTable* twists = nullptr; //!< twist: the table
  const Reference* trajectory = nullptr;      //!< trajectory: the poses to follow (the main board's rigfw/pose_tracker.hpp)
};

//! The time section 2.6's speed profile takes over a path of `length_m`: the nominal speed, then
//! the linear fall of the speed with the distance left over the slow-down zone, to the stop
//! tolerance.
double wheel_leg_nominal_time(const WheelLegTracker& t, double length_m, double slow_down_m);

//! One run's settings.
struct WheelLegSettings {
  double x0_m = 0, y0_m = 0, theta0_rad = 0; //!< the start pose
  double hold_s = 1;                         //!< twist: simulated time after the table ends
  int precision = 0;                         //!< CSV significant digits (0: shortest round trip)
};

//! A joint board's fault, when it was first seen.
struct WheelLegFault {
  int leg = 0, joint = 0;
  std::string fault;
  double t_s = 0;
};

//! What a run did (written by --summary as "rig.wheel-leg-summary/1").
struct WheelLegSummary {
  std::string model, scenario, command;
  double duration_s = 0;
  //! over the main board's periods while following: the distance to the path (|e_cross|), or with a
  //! twist table or a trajectory, to the reference point
  double max_position_error_m = 0, mean_position_error_m = 0;
  double max_heading_error_rad = 0, mean_heading_error_rad = 0; //!< |e_theta|
  std::optional<double> time_to_target_s;   //!< when the tracker found the robot at its target
  std::optional<double> target_distance_m;  //!< the true pose's distance from the target then
  double nominal_time_s = 0;                //!< what the command takes as given
  double final_x_m = 0, final_y_m = 0, final_theta_rad = 0;
  //! energy books (J)
  double electrical_J = 0, push_J = 0, copper_J = 0, friction_J = 0, damping_J = 0, slip_J = 0;
  double kinetic_J = 0, spring_J = 0;       //!< their change over the run
  std::vector<WheelLegFault> faults;
  bool stopped_on_fault = false;
  struct Column {
    std::string name, unit;
  };
  std::vector<Column> columns;
};

//! Runs the robot on its command; writes the log (comments: `provenance`, then a twist table's) to
//! `out` and returns the summary. A path run lasts 1.5 times its nominal time and 2 s more; the
//! errors are taken until the robot stops. A run that stops being finite fails (1) after its log.
WheelLegSummary run_wheel_leg(const WheelLegModel& m, const WheelLegScenario& scenario, const WheelLegSettings& settings,
                              const WheelLegCommand& command, std::ostream& out, const io::Provenance& provenance);

//! Writes a summary as JSON, with the run's inputs.
void write_wheel_leg_summary(std::ostream& out, const WheelLegSummary& s, const RunInputs& inputs);

//! sim-run wheel-leg's options (man/man1/sim-run.1); files by path, "-" for the streams.
struct WheelLegRunOptions {
  std::string model = "wheel-leg";   //!< by name in share/rig or by path
  std::string scenario;              //!< rig.wheel-leg-scenario/1 by name in share/rig/scenarios or path; empty: none
  std::string path;                  //!< "line", "arc", or empty: the twist table on `input`
  std::vector<Eigen::Vector2d> points; //!< line: from, to; arc: the three points
  std::string input = "-";           //!< the twist table or the pose trajectory
  std::optional<double> start_heading_rad; //!< the start heading; default: the path's tangent (a twist table: 0; a trajectory: its first heading)
  std::string output = "-";          //!< the log
  std::string summary;               //!< the summary document; empty: none
  int precision = 0;
  std::vector<std::string> set;      //!< --set model.PATH=VALUE or scenario.PATH=VALUE overrides (run_inputs.hpp)
};

//! The whole job: every input read and checked before the log's first byte, then one run;
//! returns the exit status (0).
int sim_run_wheel_leg(const WheelLegRunOptions& options, const io::Streams& streams);

} // namespace rig::sim
