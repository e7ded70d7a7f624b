#pragma once
// log-plot: figures of CSV logs. Options as the command line gives them, the figure
// they describe, and the whole run from files to the output.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rig/io/csv.hpp"
#include "rig/io/streams.hpp"
#include "rig/plot/figure.hpp"
#include "rig/plot/render.hpp"

namespace rig::plot {

//! One --xy pair of columns.
struct PathSpec {
  std::string x, y;
};

//! What to plot, as the command line says it.
struct PlotOptions {
  std::vector<std::string> files;                //!< CSV logs; empty: stdin
  std::vector<std::string> labels;               //!< one per file; default: the file's name
  std::string x;                                 //!< the x column; empty: t (or the row number without t)
  std::vector<std::vector<std::string>> panels;  //!< columns of each panel; empty: every other column in one
  std::vector<PathSpec> paths;                   //!< --xy pairs, all in one panel with equal scale
  std::vector<std::pair<std::size_t, HLine>> hlines; //!< a limit line and its panel's index
  std::string events;                            //!< a state column whose changes are marked
  std::string title;
};

//! What log-plot writes: a picture file's format, or the preview in text for a terminal.
enum class Picture { svg, png, pdf, text };

//! Where the picture goes and how big it is.
struct OutputOptions {
  std::string path;               //!< -o; empty or "-": stdout
  std::optional<Picture> format;  //!< none: by the extension of path
  Page page;
};

//! log-plot's options: what to plot, where, and whether standard output is a terminal.
struct LogPlotOptions {
  PlotOptions plot;
  OutputOptions output;
  bool out_is_terminal = false; //!< the streams' output is a terminal: a preview sized to it by default
};

//! A log read for plotting: its label and the columns the figure needs.
struct Log {
  std::string label;
  std::string name; //!< for diagnostics
  std::vector<std::string> columns;
  std::vector<Values> values; //!< by column index; only the needed columns are filled
  std::size_t rows = 0;
};

//! Reads the rest of a CSV log, keeping the columns `needed` (the others are checked but not
//! kept). An unknown column is a data error that lists the columns there are; so is a log with
//! no rows. `size_bytes`, the input's size when known (0 if not), lets the columns be sized once.
Log read_log(io::CsvReader& reader, const std::vector<std::string>& needed, std::uintmax_t size_bytes = 0);

//! The columns a plot needs from every log (x, series, events), after the defaults are applied
//! for the columns of `header`.
std::vector<std::string> needed_columns(const PlotOptions& options, const std::vector<std::string>& header);

//! Columns in one panel by default, at most; and panels, past which panels take more columns.
inline constexpr std::size_t panel_columns_max = 8;
inline constexpr std::size_t panels_max = 6;

//! The panels of a plot of `columns` when none are given: one panel of up to panel_columns_max;
//! more columns go to panels of one unit each (neighbouring small groups shared), cut into
//! nearly equal parts of at most panel_columns_max, or more when panels_max would be passed.
std::vector<std::vector<std::string>> default_panels(const std::vector<std::string>& columns);

//! The figure of the logs: series, axis labels with units, legend labels, events, limits.
Figure build_figure(const PlotOptions& options, const std::vector<Log>& logs);

//! The output format for the options: --format, else the extension of -o, else SVG on a pipe
//! and the terminal preview on a terminal. An extension of no known format is a usage error.
Picture choose_format(const OutputOptions& output, bool stdout_is_terminal);

//! The whole program: reads the logs (the streams' input when there are none), builds the
//! figure and writes it; a file appears only when all went well.
int log_plot(const LogPlotOptions& options, const io::Streams& streams);

} // namespace rig::plot
