// sim-run wheel-leg as one library call: the model, the scenario and the whole twist table read
// and checked first, then the run; the log and the summary are put in place only when it succeeds.
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "rig/io/csv.hpp"
#include "rig/io/data.hpp"
#include "rig/io/error.hpp"
#include "rig/io/files.hpp"
#include "rig/io/json.hpp"
#include "rig/sim/run_inputs.hpp"
#include "rig/sim/run_streams.hpp"
#include "rig/sim/summary_document.hpp"
#include "rig/sim/wheel_leg_run.hpp"
#include "rig/sim/run_outputs.hpp"

namespace rig::sim {

namespace {

// a figure a run may not have (a target never reached) is null
io::Json figure(const std::optional<double>& v) { return v ? io::Json(*v) : io::Json(nullptr); }

} // namespace

void write_wheel_leg_summary(std::ostream& out, const WheelLegSummary& s, const RunInputs& inputs) {
  io::Json j = summary_document("rig.wheel-leg-summary/1", "wheel-leg", inputs);
  // Table 8's figures: the mean and maximum of the absolute errors
  j["position_error_m"] = {{"max", s.max_position_error_m}, {"mean", s.mean_position_error_m}};
  j["heading_error_rad"] = {{"max", s.max_heading_error_rad}, {"mean", s.mean_heading_error_rad}};
  j["time_to_target_s"] = figure(s.time_to_target_s);
  j["target_distance_m"] = figure(s.target_distance_m);
  j["model"] = s.model;
  j["scenario"] = s.scenario;
  j["command"] = s.command;
  j["duration_s"] = s.duration_s;
  j["nominal_time_s"] = s.nominal_time_s;
  j["final_pose"] = {{"x", s.final_x_m}, {"y", s.final_y_m}, {"theta", s.final_theta_rad}};
  j["energy_J"] = {{"electrical", s.electrical_J}, {"push", s.push_J},       {"copper", s.copper_J},
                   {"friction", s.friction_J},     {"damping", s.damping_J}, {"slip", s.slip_J},
                   {"kinetic_change", s.kinetic_J}, {"spring_change", s.spring_J}};
  io::Json faults = io::Json::array();
  for (const auto& f : s.faults) faults.push_back({{"leg", f.leg}, {"joint", f.joint}, {"fault", f.fault}, {"t_s", f.t_s}});
  j["faults"] = faults;
  j["stopped_on_fault"] = s.stopped_on_fault;
  io::Json columns = io::Json::array();
  for (const auto& c : s.columns) columns.push_back({{"name", c.name}, {"unit", c.unit}});
  j["columns"] = columns;
  write_summary_document(out, j);
}

int sim_run_wheel_leg(const WheelLegRunOptions& o, const io::Streams& streams) {
  check_run_streams(o.path.empty() ? o.input : "", "", o.summary, o.output);
  // the model and the scenario as read, with their --set overrides, recorded for the summary
  RunInputs inputs(streams.provenance, o.set, {"model", "scenario"});
  const WheelLegModel model = inputs.read("model", o.model, io::find_data(o.model, io::DataKind::model), parse_wheel_leg_model);
  WheelLegScenario scenario;
  if (o.scenario.empty()) inputs.none("scenario");
  else scenario = inputs.read("scenario", o.scenario, io::find_data(o.scenario, io::DataKind::scenario), parse_wheel_leg_scenario);

  WheelLegCommand command;
  WheelLegSettings settings;
  settings.precision = o.precision;
  std::optional<WheelLegTwistTable> twists;
  std::optional<Reference> trajectory;
  if (o.path.empty()) {
    // the whole table, every row checked, before the log's first byte: a pose trajectory when it
    // has gen-trajectory's x column, else a twist table
    io::Input in(o.input, streams.in);
    io::CsvReader reader(in.stream(), in.name());
    if (reader.find("x")) {
      trajectory.emplace(reader);
      command.kind = WheelLegCommand::Kind::trajectory;
      command.trajectory = &*trajectory;
      double r[6];
      (void)trajectory->at(0, r);
      settings.x0_m = r[0], settings.y0_m = r[1];
      settings.theta0_rad = o.start_heading_rad.value_or(r[2]);
    } else {
      twists.emplace(reader);
      command.twists = &*twists;
      settings.theta0_rad = o.start_heading_rad.value_or(0.0);
    }
  } else {
    const bool line = o.path == "line";
    if (!line && o.path != "arc") fail_usage(fmt::format("--path {}: expected line or arc", o.path));
    const std::size_t want = line ? 2 : 3;
    if (o.points.size() != want)
      fail_usage(line ? "--path line: expected --from X,Y and --to X,Y" : "--path arc: expected --through X,Y X,Y X,Y");
    command.kind = line ? WheelLegCommand::Kind::line : WheelLegCommand::Kind::arc;
    command.points = o.points;
    // the start: the path's first point, heading along it (its tangent there) unless told
    const Eigen::Vector2d p0 = o.points[0];
    Eigen::Vector2d tangent = o.points[1] - p0;
    if (!line) {
      // the arc's tangent at p0: perpendicular to the radius, turned the way the arc goes
      const Eigen::Vector2d a = o.points[1] - p0, b = o.points[2] - p0;
      const double d = 2 * (a.x() * b.y() - a.y() * b.x());
      if (d == 0) fail_usage("--through: the three points are on one line: expected an arc");
      const Eigen::Vector2d c(( b.y() * a.squaredNorm() - a.y() * b.squaredNorm()) / d, (a.x() * b.squaredNorm() - b.x() * a.squaredNorm()) / d);
      tangent = d > 0 ? Eigen::Vector2d(c.y(), -c.x()) : Eigen::Vector2d(-c.y(), c.x());
    }
    settings.x0_m = p0.x(), settings.y0_m = p0.y();
    settings.theta0_rad = o.start_heading_rad.value_or(std::atan2(tangent.y(), tangent.x()));
  }

  return run_with_outputs(
      o.output, o.summary, streams,
      [&](std::ostream& log) { return run_wheel_leg(model, scenario, settings, command, log, streams.provenance); },
      [&](std::ostream& out, const WheelLegSummary& s) { write_wheel_leg_summary(out, s, inputs); });
}

} // namespace rig::sim
