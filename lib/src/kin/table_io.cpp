#include "table_io.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "rig/io/flag_checks.hpp"
#include "rig/kin/solve.hpp"

namespace rig::kin {

std::string leg_column(int leg, std::string_view what) { return fmt::format("leg{}_{}", leg, what); }

namespace detail {

std::size_t need(const io::CsvReader& reader, std::string_view name, std::string_view needed_by) {
  if (const auto i = reader.find(name)) return *i;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < reader.columns().size() && i < 40; ++i) names.push_back(io::clip_text(reader.columns()[i]));
  if (reader.columns().size() > 40) names.push_back(fmt::format("and {} more", reader.columns().size() - 40));
  fail_data(fmt::format("no column '{}' in the input: {} needs it; the input has: {}", name, needed_by, fmt::join(names, ", ")),
            Where{reader.name()});
}

std::optional<std::size_t> time_column(io::CsvReader& reader) {
  const auto t = reader.find("t");
  if (t) reader.require_increasing(*t);
  return t;
}

bool next_row(io::CsvReader& reader, io::CsvWriter& writer) {
  const bool more = reader.next();
  for (const auto& c : reader.take_comments()) writer.comment(c);
  return more;
}

RowLayout::RowLayout(const io::CsvReader& reader, std::vector<std::string> produced) {
  const auto& in = reader.columns();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (std::find(produced.begin(), produced.end(), in[i]) != produced.end()) continue;
    keep_.push_back(i);
    header_.push_back(in[i]);
  }
  header_.insert(header_.end(), produced.begin(), produced.end());
  row_.resize(header_.size());
}

double* RowLayout::begin_row(const io::CsvReader& reader) {
  for (std::size_t k = 0; k < keep_.size(); ++k) row_[k] = reader[keep_[k]];
  return row_.data() + keep_.size();
}

} // namespace detail
} // namespace rig::kin
