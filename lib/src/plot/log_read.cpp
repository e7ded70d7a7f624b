// Reading logs for plotting (log_plot.hpp): only the columns the figure needs are kept, so a
// million-row log with many columns stays small.
#include <fmt/format.h>

#include "rig/plot/log_plot.hpp"

namespace rig::plot {

Log read_log(io::CsvReader& reader, const std::vector<std::string>& needed) {
  Log log;
  log.name = reader.name();
  log.columns = reader.columns();
  log.values.resize(log.columns.size());
  // resolve every needed column before reading rows: an unknown name fails at once
  std::vector<std::size_t> index;
  for (const auto& c : needed) index.push_back(reader.require(c));
  std::vector<std::vector<double>> data(index.size());
  while (reader.next()) {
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
