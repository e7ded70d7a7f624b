#pragma once
// sim-run summarize: the summaries of a sweep's runs as one CSV table, one row per summary, for
// log-plot. Its columns are the run's varied inputs, read from each summary's "inputs" (the seed
// and every --set path, never a file name), then the summary's numeric results by dotted name.
#include <string>
#include <vector>

#include "rig/io/json.hpp"
#include "rig/io/streams.hpp"

namespace rig::sim {

//! sim-run summarize's options (man/man1/sim-run.1, SWEEPS).
struct SummarizeOptions {
  std::vector<std::string> summaries; //!< summary files, in the order of the rows
  int precision = 0;                  //!< significant digits (0: shortest round trip)
};

//! The table of a sweep: column names, one row per summary, and notes for the CSV's comments.
struct SweepTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> notes;
};

//! The table of summaries of one schema and plant (the first's): "seed" when the plant has one,
//! then each --set path (inputs.set), then every number of the results (objects flattened with
//! dotted names, "position_error_m.max"; a boolean as 0 or 1; strings and arrays left out; a
//! result that is null in some summary left out, with a note). A summary of another schema or
//! plant, without inputs, with other --set paths or other results than the first, or with a
//! --set value that is not a number, is a data error (65) naming its file.
SweepTable sweep_table(const std::vector<io::Document>& summaries);

//! The whole job: reads every summary (a missing one exits 66, a malformed one 65), then writes
//! the table as CSV to the streams' out, nothing before all are read; returns 0.
int sim_run_summarize(const SummarizeOptions& options, const io::Streams& streams);

} // namespace rig::sim
