// The CSV reader (rig/io/csv.hpp) on any text; the first input byte sets its options: bit 0
// accepts nan/inf, bit 1 asks the first column to increase, bit 2 reads through read_table.
// Invariants: a refusal is a data error (65) naming the input; every row has a value for every
// column, finite unless nan/inf were accepted, the checked column strictly increasing; and the
// table written back by CsvWriter (shortest round-trip numbers) reads back to the same names and
// the same numbers.
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "rig/io/csv.hpp"
#include "rig/io/error.hpp"

namespace {

// the same number: equal doubles are the same bits but for -0, which the writer prints as 0
// (csv_writer.cpp), and nan reads back as a nan
bool same_number(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b;
}

// the whole table: column names and data[column][row]
rig::io::Table read_streaming(std::istream& in, rig::io::CsvReader::Options options, bool increasing) {
  rig::io::CsvReader reader(in, "fuzz.csv", options);
  rig::io::Table t;
  t.columns = reader.columns();
  t.data.resize(t.columns.size());
  if (increasing) reader.require_increasing(0);
  std::size_t last_line = reader.line();
  while (reader.next()) {
    FUZZ_CHECK(reader.row().size() == t.columns.size());
    FUZZ_CHECK(reader.line() > last_line);
    last_line = reader.line();
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const double v = reader[c];
      FUZZ_CHECK(options.allow_nonfinite || std::isfinite(v));
      t.data[c].push_back(v);
    }
    if (increasing && t.data[0].size() > 1) FUZZ_CHECK(t.data[0][t.data[0].size() - 2] < t.data[0].back());
  }
  t.comments = reader.comments();
  return t;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t n) {
  if (n == 0) return 0;
  rig::io::CsvReader::Options options;
  options.allow_nonfinite = (data[0] & 1) != 0;
  const bool increasing = (data[0] & 2) != 0;
  const bool whole = (data[0] & 4) != 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, n - 1));
  rig::io::Table table;
  try {
    table = whole && !increasing ? rig::io::read_table(in, "fuzz.csv", options) : read_streaming(in, options, increasing);
  } catch (const rig::Error& e) {
    FUZZ_CHECK(e.code() == rig::Exit::data && e.where().file == "fuzz.csv");
    return 0;
  }
  FUZZ_CHECK(!table.columns.empty() && table.data.size() == table.columns.size());
  for (const auto& c : table.comments) FUZZ_CHECK(c.find('#') != std::string::npos);

  // written back and read again: the same names, the same numbers
  std::ostringstream out;
  {
    // a small hold: the writer's buffer is sized by it (32 MiB by default, slow to map per input)
    rig::io::CsvWriter::Options wo;
    wo.hold_bytes = 4096;
    rig::io::CsvWriter writer(out, wo);
    writer.header(table.columns);
    std::vector<double> row(table.columns.size());
    for (std::size_t r = 0; r < table.rows(); ++r) {
      for (std::size_t c = 0; c < row.size(); ++c) row[c] = table.data[c][r];
      writer.row(row);
    }
    writer.finish();
  }
  std::istringstream back(out.str());
  const rig::io::Table again = rig::io::read_table(back, "fuzz.csv", options);
  FUZZ_CHECK(again.columns == table.columns && again.rows() == table.rows());
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    for (std::size_t r = 0; r < table.rows(); ++r) FUZZ_CHECK(same_number(again.data[c][r], table.data[c][r]));
  return 0;
}
