#pragma once
// sim-run joint: the single-joint spring rig of the wheel-legged robot paper (section 3) on the
// generic loop (rig/sim/loop.hpp): the free link released from an angle, its angle logged at
// each sample, its settling and rise times reported beside the paper's 188 ms and 37 ms.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "rig/io/streams.hpp"
#include "rig/sim/joint_model.hpp"

namespace rig::sim {

class RunInputs; // what the run was given (run_inputs.hpp), recorded in its summary

//! The job's options, as the command line gives them.
struct JointRunOptions {
  std::string model = "joint-rig";            //!< by name in share/rig or by path
  std::optional<double> release_angle_rad;    //!< default: the model's
  std::optional<double> duration_s;           //!< default: the model's
  double dt_s = 1e-4;                         //!< physics step; must divide the sample period
  std::string summary;                        //!< JSON summary file; "-" for standard output when the log has -o
  std::string output = "-";                   //!< the log: a file, or "-" for standard output
  int precision = 0;                          //!< CSV significant digits (0: shortest round trip)
  std::vector<std::string> set;               //!< --set model.PATH=VALUE overrides (run_inputs.hpp)
};

//! One run's settings, checked against its model.
struct JointSettings {
  double release_angle_rad = 0;
  double duration_s = 0;
  double dt_s = 1e-4;
  int precision = 0;
};

//! What a run did (written by --summary as "rig.joint-summary/1").
struct JointSummary {
  std::string model;
  double inertia_kgm2 = 0;
  double release_angle_rad = 0, final_angle_rad = 0, duration_s = 0;
  double settle_time_s = 0;                //!< 2 % band of the travel, about the final angle
  std::optional<double> rise_time_s;       //!< 98 % of the travel, from the release
  double overshoot = 0;                    //!< the largest swing past the final angle, of the travel
  std::optional<double> at_rest_s;         //!< the first sample with friction holding the link
  std::int64_t stops = 0;                  //!< times the link came to rest
  double paper_settle_time_s = 0, paper_rise_time_s = 0;
  struct Column {
    std::string name, unit;
  };
  std::vector<Column> columns;             //!< the log's columns and their units
};

//! The model's defaults under the options' overrides; a usage error (2) naming the flag for a
//! release angle friction holds or beyond the travel, a duration out of (0, 600] s or under two
//! samples, or a step that does not divide the sample period.
JointSettings joint_settings(const JointModel& m, const JointRunOptions& o);

//! Runs the rig, writing the log (its comments: `provenance`) to `out`; returns the summary.
JointSummary run_joint(const JointModel& m, const JointSettings& settings, std::ostream& out, const io::Provenance& provenance);

//! Writes a summary as JSON, with the run's inputs.
void write_joint_summary(std::ostream& out, const JointSummary& s, const RunInputs& inputs);

//! The whole job: model, settings, log to -o or the streams' out, summary. Returns the exit status.
int sim_run_joint(const JointRunOptions& options, const io::Streams& streams);

} // namespace rig::sim
