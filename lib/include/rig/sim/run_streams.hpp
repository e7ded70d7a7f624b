#pragma once
// Which of sim-run's inputs and outputs may be a standard stream: the log goes to standard output
// or its -o file, the summary to a file of its own, and only one input comes from standard input.
#include <string>

namespace rig::sim {

//! Usage errors (2) for: a summary where the log goes: --summary "-" or the file or pipe standard
//! output writes to (a terminal or /dev/null aside) while the log is on standard output, or the
//! log's own -o file; --gains "-", or the pipe or terminal on standard input, while the reference
//! is read from standard input. `reference` and `output` are the arguments ("-": the streams).
void check_run_streams(const std::string& reference, const std::string& gains, const std::string& summary,
                       const std::string& output = "-");

} // namespace rig::sim
