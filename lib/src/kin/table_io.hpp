#pragma once
// Shared plumbing of kin-solve's streams: needed columns, pass-through columns, the output row.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rig/io/csv.hpp"

namespace rig::kin::detail {

//! A column a job needs, or a data error naming it, what needs it and the columns there are.
std::size_t need(const io::CsvReader& reader, std::string_view name, std::string_view needed_by);

//! The optional time column `t`, checked to increase strictly when present.
std::optional<std::size_t> time_column(io::CsvReader& reader);

//! The next input row, with the comment lines read before it carried to the output in their
//! place (and those after the last row at the end); false at the end of the input.
bool next_row(io::CsvReader& reader, io::CsvWriter& writer);

//! Output layout: the input's columns that the job does not write, in their order, then the
//! job's own columns. An input column with the name of an output column is replaced.
class RowLayout {
 public:
  RowLayout(const io::CsvReader& reader, std::vector<std::string> produced);
  [[nodiscard]] const std::vector<std::string>& header() const { return header_; }
  //! Copies the kept input cells of the current row into the row buffer; returns where the
  //! job's own values start.
  double* begin_row(const io::CsvReader& reader);
  [[nodiscard]] const std::vector<double>& row() const { return row_; }

 private:
  std::vector<std::size_t> keep_;
  std::vector<std::string> header_;
  std::vector<double> row_;
};

} // namespace rig::kin::detail
