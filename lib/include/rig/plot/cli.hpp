#pragma once
// The command line of log-plot: CLI11 options and their meaning as PlotOptions/OutputOptions.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "rig/plot/log_plot.hpp"

namespace rig::plot {

//! The command line as given, and the options it means once finish() has run.
struct CommandLine {
  PlotOptions plot;
  OutputOptions output;
  std::string y;                   //!< --y COLS: the first panel
  std::vector<std::string> panels; //!< --panel COLS: one more panel each
  std::vector<std::string> xy;     //!< --xy X,Y
  std::vector<std::string> hlines; //!< --hline VALUE[:LABEL]
  std::string size = "800x600";    //!< --size WxH
};

//! Adds log-plot's options, its positional FILE arguments and its help footer to an app.
void add_options(CLI::App& app, CommandLine& cl);

//! Turns the parsed strings into options: column lists split at commas, sizes and limits read,
//! and each --hline given to the panel named last before it. Bad values are usage errors.
void finish(const CLI::App& app, CommandLine& cl);

} // namespace rig::plot
