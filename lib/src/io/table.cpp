#include <algorithm>

#include "rig/io/csv.hpp"

namespace rig::io {

std::optional<std::size_t> Table::find(std::string_view name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - columns.begin());
}

Table read_table(std::istream& in, const std::string& name, CsvReader::Options options) {
  CsvReader reader(in, name, options);
  Table table;
  table.columns = reader.columns();
  table.data.resize(table.columns.size());
  while (reader.next()) {
    const auto row = reader.row();
    for (std::size_t i = 0; i < row.size(); ++i) table.data[i].push_back(row[i]);
  }
  table.comments = reader.comments();
  return table;
}

} // namespace rig::io
