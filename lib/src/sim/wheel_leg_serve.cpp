// sim-run wheel-leg --serve (rig/sim/wheel_leg_serve.hpp): the emulated robot stepped on its
// virtual clock, the host's bytes in before each physics step and the main board's out after it.
#include "rig/sim/wheel_leg_serve.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "rig/io/csv.hpp"
#include "rig/io/data.hpp"
#include "rig/sim/run_inputs.hpp"
#include "rig/sim/run_outputs.hpp"
#include "rig/sim/run_streams.hpp"
#include "rig/sim/summary_document.hpp"
#include "rig/sim/wheel_leg_robot.hpp"
#include "serve_session.hpp"

namespace rig::sim {

namespace {

struct ServedRun {
  double duration_s = 0, x_m = 0, y_m = 0, theta_rad = 0;
  WheelLegRobotCounts counts;
  std::vector<ColumnName> columns;
};

ServedRun serve(const WheelLegModel& m, const WheelLegRunOptions& job, const ServeOptions& o, const io::Streams& streams, std::ostream& out) {
  WheelLegRobot robot(m, 0, 0, job.start_heading_rad.value_or(0.0));
  if (!o.self_test_fails.empty()) {
    std::vector<std::string> versions;
    for (std::size_t at = 0; at <= o.self_test_fails.size();) {
      const std::size_t comma = std::min(o.self_test_fails.find(',', at), o.self_test_fails.size());
      versions.push_back(o.self_test_fails.substr(at, comma - at));
      at = comma + 1;
    }
    robot.fail_self_test_of(versions);
  }
  ServeSession session(o, streams.err, '\0');
  io::CsvWriter log(out, io::CsvWriter::Options{job.precision, 32u << 20, false});
  log.comment(streams.provenance.comment());
  std::vector<std::string> names;
  for (const auto& c : robot.columns()) names.push_back(c.name);
  log.header(names);
  const auto log_every = static_cast<std::int64_t>(std::llround(m.boards.main_period_s / robot.step_s()));
  const auto end_step = o.max_time_s > 0 ? static_cast<std::int64_t>(std::llround(o.max_time_s / robot.step_s())) : INT64_MAX;
  std::vector<double> row;
  std::string in;
  session.open(0, "wheel-legged robot's main board");
  for (std::int64_t n = 0;; ++n) {
    if (n % log_every == 0 || n == end_step) {
      robot.row(row);
      log.row(row);
    }
    if (n == end_step) break;
    // the host's bytes by this step's start (paced: by its wall time)
    in.clear();
    session.set_time(robot.time_s());
    if (session.paced()) {
      if (!session.wait_until(robot.time_s(), in)) break;
    } else {
      session.receive(in, std::chrono::microseconds(0));
      for (robot.from_host(in), in.clear(); robot.waits_for_host() && !session.holding() && !session.should_end();
           robot.from_host(in), in.clear())
        session.receive(in, ServeSession::slice);
      if (session.should_end()) break;
    }
    robot.from_host(in);
    robot.step();
    session.send(robot.to_host());
  }
  log.finish();
  session.report_dropped();
  return {robot.time_s(), robot.x_m(), robot.y_m(), robot.theta_rad(), robot.counts(), robot.columns()};
}

void write_summary(std::ostream& out, const ServedRun& r, const std::string& model, const RunInputs& inputs) {
  io::Json j = summary_document("rig.wheel-leg-serve-summary/1", "wheel-leg", inputs);
  j["model"] = model;
  j["duration_s"] = r.duration_s;
  j["final_pose"] = {{"x", r.x_m}, {"y", r.y_m}, {"theta", r.theta_rad}};
  j["host_line"] = {{"frames", r.counts.host_frames}, {"bad_frames", r.counts.bad_host_frames}, {"routed", r.counts.routed},
                    {"watchdog_stops", r.counts.watchdog_stops}, {"stream_rows_late", r.counts.stream_late_rows}};
  j["leg_bus_utilization"] = r.counts.bus_utilization;
  io::Json columns = io::Json::array();
  for (const auto& c : r.columns) columns.push_back({{"name", c.name}, {"unit", c.unit}});
  j["columns"] = columns;
  write_summary_document(out, j);
}

} // namespace

int run_served_wheel_leg(const WheelLegRunOptions& o, const ServeOptions& serve_options, const io::Streams& streams) {
  check_run_streams("", "", o.summary, o.output);
  RunInputs inputs(streams.provenance, o.set, {"model"});
  const WheelLegModel model = inputs.read("model", o.model, io::find_data(o.model, io::DataKind::model), parse_wheel_leg_model);
  return run_with_outputs(
      o.output, o.summary, streams, [&](std::ostream& log) { return serve(model, o, serve_options, streams, log); },
      [&](std::ostream& out, const ServedRun& r) { write_summary(out, r, model.name, inputs); });
}

} // namespace rig::sim
