// sim-run joint as one library call: the model, the checked settings, the log on -o or the
// streams' out and the summary; every output is put in place only when the run succeeded.
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "rig/io/data.hpp"
#include "rig/io/error.hpp"
#include "rig/io/files.hpp"
#include "rig/io/flag_checks.hpp"
#include "rig/sim/joint_run.hpp"
#include "rig/sim/run_inputs.hpp"
#include "rig/sim/run_streams.hpp"

namespace rig::sim {

namespace {

// the summary and the log must not land in one file (the rules of sim-run airsat; no input here)
void check_outputs(const JointRunOptions& o) {
  if (!o.summary.empty()) check_run_streams("", "", o.summary, o.output);
}

} // namespace

int sim_run_joint(const JointRunOptions& o, const io::Streams& streams) {
  check_outputs(o);
  // the model as read, with its --set overrides, recorded for the summary
  RunInputs inputs(streams.provenance, o.set, {"model"});
  const JointModel m = inputs.read("model", o.model, io::find_data(o.model, io::DataKind::model), parse_joint_model);
  const JointSettings settings = joint_settings(m, o);
  // outputs open before any work: a directory or a file that may not be written fails here
  std::optional<io::Output> log_file, summary_file;
  if (!o.output.empty() && o.output != "-") log_file.emplace(o.output);
  if (!o.summary.empty() && o.summary != "-") summary_file.emplace(o.summary);
  std::ostream& log = log_file ? log_file->stream() : streams.out;
  const JointSummary sum = run_joint(m, settings, log, streams.provenance);
  if (log_file) log_file->commit();
  if (!o.summary.empty()) {
    write_joint_summary(summary_file ? summary_file->stream() : streams.out, sum, inputs);
    if (summary_file) summary_file->commit();
    else streams.out.flush();
  }
  return 0;
}

} // namespace rig::sim
