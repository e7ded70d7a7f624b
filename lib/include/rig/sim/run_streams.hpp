#pragma once
// Which of sim-run's inputs and outputs may be a standard stream: the log always goes to standard
// output, and only one input can come from standard input.
#include <string>

namespace rig::sim {

//! Usage errors (2) for: --summary "-", or the file or pipe standard output writes the log to
//! (a terminal or /dev/null aside); --gains "-", or the pipe or terminal on standard input,
//! while the reference is read from standard input. `reference` is the argument ("-": stdin).
void check_run_streams(const std::string& reference, const std::string& gains, const std::string& summary);

} // namespace rig::sim
