// Reading logs for plotting (log_plot.hpp): only the columns the figure needs are kept, so a
// million-row log with many columns stays small.
#include <algorithm>
#include <new>

#include <fmt/format.h>

#include "rig/plot/log_plot.hpp"

namespace rig::plot {

namespace {

// size the columns once for the rows a file of this size holds, judged by its first row: a
// million-row log is then read without regrowing (and copying) its columns. The estimate errs
// high by a quarter; memory reserved and never written costs no pages.
void reserve(std::vector<std::vector<double>>& data, const io::CsvReader& reader, std::uintmax_t size_bytes) {
  const std::size_t n = reader.columns().size();
  const std::size_t last_start = reader.where(n - 1).col; // the last cell's column, from 1
  const double row_bytes = n > 1 ? static_cast<double>(last_start) * static_cast<double>(n) / static_cast<double>(n - 1) : 8.0;
  const double rows = static_cast<double>(size_bytes) / std::max(row_bytes, 2.0) * 1.25 + 16;
  if (rows > 1e9) return; // beyond what we should reserve on a guess
  try {
    for (auto& d : data) d.reserve(static_cast<std::size_t>(rows));
  } catch (const std::bad_alloc&) {
    // a guess too big for this machine: grow as rows come instead
  }
}

} // namespace

Log read_log(io::CsvReader& reader, const std::vector<std::string>& needed, std::uintmax_t size_bytes) {
  Log log;
  log.name = reader.name();
  log.columns = reader.columns();
  log.values.resize(log.columns.size());
  // resolve every needed column before reading rows: an unknown name fails at once
  std::vector<std::size_t> index;
  for (const auto& c : needed) index.push_back(reader.require(c));
  std::vector<std::vector<double>> data(index.size());
  while (reader.next()) {
    if (log.rows == 0 && size_bytes > 0 && !index.empty()) reserve(data, reader, size_bytes);
    for (std::size_t k = 0; k < index.size(); ++k) data[k].push_back(reader[index[k]]);
    ++log.rows;
  }
  if (log.rows == 0) fail_data("no rows: the log has a header but no data to plot", Where{log.name});
  for (std::size_t k = 0; k < index.size(); ++k) {
    if (!log.values[index[k]]) log.values[index[k]] = std::make_shared<const std::vector<double>>(std::move(data[k]));
  }
  return log;
}

} // namespace rig::plot
