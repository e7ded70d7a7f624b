#pragma once
// sim-run airsat as one library call: the model, the gains at its control period, the scenario,
// the reference read whole, the run and its summary, wired as the program does it.
#include <string>
#include <vector>

#include "rig/io/streams.hpp"
#include "rig/sim/airsat_run.hpp"

namespace rig::sim {

//! sim-run airsat's options (man/man1/sim-run.1); files by path, "-" for the streams.
struct AirsatRunOptions {
  std::string gains;             //!< rig.gains/1 from lqi-gains; "-": the streams' input (the reference then a file)
  std::string model = "airsat";  //!< plant model, a name in share/rig or a path
  std::string scenario;          //!< rig.scenario/1, a name in share/rig/scenarios or a path; empty: none
  std::string reference = "-";   //!< reference CSV (t, x, y, theta, vx, vy, omega)
  std::string output = "-";      //!< the log, a CSV; replaced only by a run that succeeds
  std::string summary;           //!< the rig.sim-summary/1 document; empty: none
  RunOptions run;                //!< step, seed, logging, settle bands, time limit, cut-off
  std::vector<std::string> set;  //!< --set model.PATH=VALUE or scenario.PATH=VALUE overrides (run_inputs.hpp)
};

//! Runs the job; returns the exit status (0). Bad input fails before the log's first byte; a
//! diverged run fails (1) after the log up to that tick went to a streamed output, and a file
//! named by `output` or `summary` is then left as it was.
//! With a `link` the board's serial line is the link's (sim-run airsat --serve): the scenario's
//! own "start" is not sent (the host starts the board) and the run lasts as the link decides.
int sim_run_airsat(const AirsatRunOptions& options, const io::Streams& streams, BoardLink* link = nullptr);

} // namespace rig::sim
