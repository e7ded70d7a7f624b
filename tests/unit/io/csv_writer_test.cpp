#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

#include "rig/io/csv.hpp"
#include "support/seed.hpp"

using rig::io::CsvReader;
using rig::io::CsvWriter;

TEST_CASE("writer: shortest round-trip numbers, comments, header") {
  std::ostringstream out;
  CsvWriter w(out);
  w.comments(std::vector<std::string>{"# from upstream"}, rig::io::Provenance{"prog", {"--flag"}});
  w.header({"t", "x"});
  w.row({0.1, -0.0});
  w.row({1e-300, 123456789012.0});
  CHECK(out.str().empty()); // held until finish
  w.finish();
  CHECK(out.str() == "# from upstream\n# prog 0.1.0 --flag\nt,x\n0.1,0\n1e-300,123456789012\n");
}

TEST_CASE("writer: --precision gives significant digits") {
  std::ostringstream out;
  CsvWriter w(out, CsvWriter::Options{.precision = 3});
  w.header({"a"});
  w.row({3.14159265});
  w.finish();
  CHECK(out.str() == "a\n3.14\n");
}

TEST_CASE("writer then reader: every double survives the round trip") {
  std::mt19937_64 rng(rig::test::seed());
  std::uniform_int_distribution<std::uint64_t> bits;
  std::vector<double> values;
  while (values.size() < rig::test::cases(100000)) {
    const std::uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  std::stringstream io;
  CsvWriter w(io, CsvWriter::Options{.hold_bytes = 4096});
  w.header({"v"});
  for (double v : values) w.row({v});
  w.finish();
  CsvReader r(io, "round");
  for (double v : values) {
    REQUIRE(r.next());
    REQUIRE(r[0] == v);
  }
  CHECK_FALSE(r.next());
}

TEST_CASE("writer then reader: a first name that begins with a byte-order mark survives, and tabs around names") {
  // found by fuzz/csv_reader.cpp (its corpus keeps the input): written plain, the mark was taken
  // for the file's own and dropped, and the table read back had no header
  // and (found the same way) names with tabs around them, which the reader trims from a plain name
  const std::vector<std::string> names = {"\xEF\xBB\xBF", "y", "q\t\t", "\tz"};
  std::ostringstream out;
  rig::io::CsvWriter w(out);
  w.header(names);
  w.row({1.0, 2.0, 3.0, 4.0});
  w.finish();
  std::istringstream in(out.str());
  const rig::io::Table t = rig::io::read_table(in, "t.csv");
  CHECK(t.columns == names);
  CHECK(t.rows() == 1);
}

TEST_CASE("writer: a run that throws before finish leaves nothing") {
  std::ostringstream out;
  {
    CsvWriter w(out);
    w.header({"a"});
    w.row({1.0});
  }
  CHECK(out.str().empty());
}

namespace {
// a stream that accepts `room` bytes and then fails, like a full disk or a closed pipe
struct FailingBuf : std::streambuf {
  std::size_t room;
  explicit FailingBuf(std::size_t n) : room(n) {}
  std::streamsize xsputn(const char*, std::streamsize n) override {
    if (static_cast<std::size_t>(n) > room) return 0;
    room -= static_cast<std::size_t>(n);
    return n;
  }
  int_type overflow(int_type c) override { return room-- > 0 ? c : traits_type::eof(); }
};
} // namespace

TEST_CASE("writer: a large table (formatted on a second thread) gives the bytes of a small one, in order") {
  std::mt19937_64 rng(rig::test::seed());
  std::normal_distribution<double> normal;
  const std::size_t rows = 30000; // past the thread's start and many batches
  std::vector<std::array<double, 3>> data(rows);
  for (auto& r : data) r = {normal(rng), normal(rng) * 1e-7, std::round(normal(rng) * 100)};
  auto write = [&](CsvWriter::Options options) {
    std::ostringstream out;
    CsvWriter w(out, options);
    w.header({"a", "b", "c"});
    for (std::size_t i = 0; i < rows; ++i) {
      if (i == 20000) w.comment("half way"); // a comment among threaded rows stays where it was written
      w.row(data[i]);
    }
    CHECK(w.rows_written() == rows);
    w.finish();
    return out.str();
  };
  // flush_each_row never uses the thread: its text is the row-by-row reference
  const std::string reference = write(CsvWriter::Options{.flush_each_row = true});
  CHECK(write(CsvWriter::Options{}) == reference);
  CHECK(write(CsvWriter::Options{.hold_bytes = 1000}) == reference); // streaming from the thread
  const std::size_t at = reference.find("# half way\n");
  REQUIRE(at != std::string::npos);
  CHECK(std::count(reference.begin(), reference.begin() + static_cast<std::ptrdiff_t>(at), '\n') == 20001);
}

TEST_CASE("writer: a write that fails on the formatting thread is an I/O error in the program") {
  FailingBuf buf(100000);
  std::ostream out(&buf);
  auto run = [&] {
    CsvWriter w(out, CsvWriter::Options{.hold_bytes = 4096});
    w.header({"a", "b"});
    for (int i = 0; i < 200000; ++i) w.row({i * 0.1, i * 1e-3});
    w.finish();
  };
  try {
    run();
    FAIL("expected an I/O error");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::io);
  }
}

TEST_CASE("writer: a large table abandoned before finish leaves nothing (held) and stops its thread") {
  std::ostringstream out;
  {
    CsvWriter w(out);
    w.header({"a"});
    for (int i = 0; i < 50000; ++i) w.row({i * 0.5});
  }
  CHECK(out.str().empty());
}

TEST_CASE("writer: with --precision, t keeps the digits that keep it strictly increasing") {
  std::ostringstream out;
  CsvWriter w(out, CsvWriter::Options{.precision = 3});
  w.header({"t", "x"});
  for (int k = 0; k <= 2002; ++k) w.row({k * 0.05, 1.0 / 3.0});
  w.finish();
  // read back: t strictly increasing at every row, the other columns at 3 digits
  std::istringstream in(out.str());
  CsvReader r(in, "out.csv");
  r.require_increasing(0);
  std::size_t rows = 0;
  while (r.next()) {
    CHECK(r[1] == 0.333);
    ++rows;
  }
  CHECK(rows == 2003);
  // where 3 digits suffice they are all there is
  CHECK(out.str().find("\n0.05,0.333\n") != std::string::npos);
  CHECK(out.str().find("\n100,0.333\n100.05,0.333\n100.1,0.333\n") != std::string::npos);
}

TEST_CASE("writer: with --precision, t stays increasing over uneven steps too") {
  // 1.96 at 1 digit rounds up to 2, past the next row's 1.97
  for (int precision = 1; precision <= 6; ++precision) {
    std::ostringstream out;
    CsvWriter w(out, CsvWriter::Options{.precision = precision});
    w.header({"t"});
    for (double t : {0.0, 1.0, 1.96, 1.97, 2.5, 2.5000001, 1e6, 1e6 + 0.01, 1e6 + 0.011}) w.row({t});
    w.finish();
    std::istringstream in(out.str());
    CsvReader r(in, "out.csv");
    r.require_increasing(0);
    std::size_t rows = 0;
    while (r.next()) ++rows;
    CHECK(rows == 9);
  }
}

TEST_CASE("writer: hold_all keeps even a table larger than hold_bytes off the output until finish") {
  std::ostringstream out;
  std::string whole;
  {
    CsvWriter w(out, CsvWriter::Options{.hold_bytes = 4096, .hold_all = true});
    w.header({"t", "x"});
    for (int k = 0; k < 20000; ++k) w.row({k * 0.01, std::sin(k * 0.01)});
    CHECK(out.str().empty());
  } // abandoned, as a run that throws: nothing was written
  CHECK(out.str().empty());
  {
    std::ostringstream plain;
    CsvWriter w(plain, CsvWriter::Options{.hold_bytes = 4096});
    w.header({"t", "x"});
    for (int k = 0; k < 20000; ++k) w.row({k * 0.01, std::sin(k * 0.01)});
    CHECK_FALSE(plain.str().empty()); // streaming began
    w.finish();
    whole = plain.str();
  }
  CsvWriter w(out, CsvWriter::Options{.hold_bytes = 4096, .hold_all = true});
  w.header({"t", "x"});
  for (int k = 0; k < 20000; ++k) w.row({k * 0.01, std::sin(k * 0.01)});
  w.finish();
  CHECK(out.str() == whole);
}

TEST_CASE("writer: a name with a comma or a quote is quoted, and reads back") {
  std::ostringstream out;
  CsvWriter w(out);
  w.header(std::vector<std::string>{"t", "v, m/s", "say \"hi\""});
  w.row({0, 1, 2});
  w.finish();
  CHECK(out.str() == "t,\"v, m/s\",\"say \"\"hi\"\"\"\n0,1,2\n");
  std::istringstream in(out.str());
  CsvReader r(in, "out.csv");
  CHECK(r.columns() == std::vector<std::string>{"t", "v, m/s", "say \"hi\""});
}
