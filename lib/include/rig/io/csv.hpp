#pragma once
// CSV tables of numbers (doc/design.md, Data contracts): a header of names, '#' comments, rows.
#include <cstddef>
#include <functional>
#include <cstdio>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rig/io/error.hpp"
#include "rig/io/streams.hpp"

namespace rig::io {

//! Streams a CSV table row by row; columns are found by name.
class CsvReader {
 public:
  struct Options {
    bool allow_nonfinite = false; //!< accept nan/inf cells (rejected by default)
  };
  //! Reads the comments and the header; `name` is used in diagnostics ("<stdin>" or a path).
  CsvReader(std::istream& in, std::string name, Options options);
  CsvReader(std::istream& in, std::string name);
  ~CsvReader();
  CsvReader(const CsvReader&) = delete;
  CsvReader& operator=(const CsvReader&) = delete;

  //! Column names in header order.
  [[nodiscard]] const std::vector<std::string>& columns() const noexcept { return columns_; }
  //! The '#' lines read so far, each as it was (with its '#').
  [[nodiscard]] const std::vector<std::string>& comments() const noexcept { return comments_; }
  //! The '#' lines read since the last call (first: those before the header), for a program
  //! that carries comments through in place: after next(), they come before the current row.
  //! Valid until the next call of next().
  std::span<const std::string> take_comments();
  //! Index of a column, if present.
  [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const;
  //! Index of a column, or a data error that names it and lists the columns there are.
  [[nodiscard]] std::size_t require(std::string_view name) const;
  //! Asks next() to check that this column strictly increases from row to row.
  void require_increasing(std::size_t column);

  //! `hook` runs before a read that would wait for input not yet there (a live pipe's): a program
  //! flushes what it holds then, so a pipeline has no buffer between its ends. `fd`: the input's
  //! descriptor, polled to tell; -1 when unknown (the hook then runs before every read that finds
  //! the stream's buffer empty).
  void on_wait(std::function<void()> hook, int fd);
  //! Reads the next row; false at the end of the input.
  bool next();
  //! The current row's values, in header order.
  [[nodiscard]] std::span<const double> row() const noexcept { return values_; }
  [[nodiscard]] double operator[](std::size_t column) const noexcept { return values_[column]; }
  //! Line number of the current row (from 1).
  [[nodiscard]] std::size_t line() const noexcept { return line_; }
  //! Place of a cell of the current row, for diagnostics.
  [[nodiscard]] Where where(std::size_t column) const;
  //! Place of the current row.
  [[nodiscard]] Where where() const;
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 private:
  bool read_line(std::string_view& line);
  bool read_content_line(std::string_view& line);
  void parse_header(std::string_view line);
  void parse_row(std::string_view line);

  std::istream& in_;
  std::string name_;
  Options options_;
  std::function<void()> wait_hook_;
  int wait_fd_ = -1;
  std::unique_ptr<char[]> buffer_; // chunk_bytes, left uninitialised: only what a refill read is used
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
  std::string carry_;
  bool carry_in_use_ = false;
  std::vector<std::string> columns_;
  std::vector<std::string> comments_;
  std::size_t comments_taken_ = 0;
  std::vector<double> values_;
  std::vector<std::size_t> cell_cols_;
  std::size_t line_ = 0;
  std::optional<std::size_t> increasing_;
  double last_increasing_ = 0.0;
  bool have_last_ = false;
};

//! Writes a CSV table; numbers as the shortest text that reads back to the same double, or
//! with `precision` significant digits. Output is held in memory until `hold_bytes` have
//! collected or finish() is called, so a run that fails early leaves nothing on its output.
//! With `precision`, a column named `t` keeps the digits that keep it strictly increasing.
//! A large table is formatted by a second thread while the program computes the next rows
//! (the same bytes either way); one writer is used from one thread.
class alignas(64) CsvWriter {
 public:
  struct Options {
    int precision = 0;                        //!< significant digits; 0 = shortest round trip
    std::size_t hold_bytes = 32u << 20;       //!< held before streaming begins
    bool flush_each_row = false;              //!< for interactive pipes
    //! Past hold_bytes, keep collecting in a temporary file instead of streaming, so nothing
    //! reaches the output before finish(): for an input that was whole from the start (a
    //! regular file), where a failure on its last row must not leave a partial table.
    bool hold_all = false;
  };
  CsvWriter(std::ostream& out, Options options);
  explicit CsvWriter(std::ostream& out);
  ~CsvWriter(); // does not flush: a run that throws discards what it held
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  //! A comment line; '#' is added if missing.
  void comment(std::string_view text);
  //! All of a reader's comments followed by this program's provenance line.
  void comments(std::span<const std::string> received, const Provenance& provenance);
  void header(std::span<const std::string> names);
  void header(std::initializer_list<std::string_view> names);
  void row(std::span<const double> values);
  void row(std::initializer_list<double> values) { row(std::span<const double>(values.begin(), values.size())); }
  //! Writes everything held and flushes the stream; throws an I/O error if the write fails.
  void finish();
  //! Writes out what is held so far and flushes the stream (nothing with hold_all: that table goes
  //! out whole at finish); for a program whose input is about to wait.
  void flush_pending();
  [[nodiscard]] std::size_t rows_written() const noexcept { return rows_; }

 private:
  struct Buffer;
  void format_row(std::span<const double> values);
  void format_time(double t);
  void append_name(std::string_view name);
  void maybe_flush();
  void write_out();
  void write_spill();
  void start_worker();
  void submit();
  void drain();
  // what the formatting thread reads for every row, then (on a cache line of its own, so the
  // two threads never write to a line the other reads) what only the program's thread writes
  std::ostream& out_;
  Options options_;
  std::unique_ptr<Buffer> buf_;
  std::FILE* spill_ = nullptr; // hold_all: what was held past hold_bytes
  std::size_t columns_ = 0;
  std::size_t t_column_ = static_cast<std::size_t>(-1);
  double last_t_ = 0.0; // the previous row's t as printed
  bool have_last_t_ = false;
  bool streaming_ = false;
  alignas(64) std::size_t rows_ = 0;
};

//! Appends one number as CSV text: shortest round trip, or `precision` significant digits.
void append_number(std::string& out, double value, int precision = 0);

//! A whole table in memory, for jobs that need every row at once (filters, plots).
struct Table {
  std::vector<std::string> columns;
  std::vector<std::string> comments;
  std::vector<std::vector<double>> data; //!< data[column][row]
  [[nodiscard]] std::size_t rows() const { return data.empty() ? 0 : data.front().size(); }
  [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const;
};

//! Reads a whole table (same checks as CsvReader).
Table read_table(std::istream& in, const std::string& name, CsvReader::Options options = {});

} // namespace rig::io
