#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "rig/io/csv.hpp"

using rig::Error;
using rig::Exit;
using rig::io::CsvReader;

namespace {
// the diagnostic a reader gives for a text
std::string error_of(const std::string& text, bool increasing_t = false) {
  std::istringstream in(text);
  try {
    CsvReader r(in, "in.csv");
    if (increasing_t) r.require_increasing(r.require("t"));
    while (r.next()) {
    }
  } catch (const Error& e) {
    CHECK(e.code() == Exit::data);
    return e.diagnostic("prog");
  }
  return {};
}
} // namespace

TEST_CASE("reader: header by name, comments kept, rows as numbers") {
  std::istringstream in("# made by hand\n# second\nt, x ,y\n0,1,2\n\n# mid\n0.5,-1e-3,+3\r\n1,2,3");
  CsvReader r(in, "in.csv");
  CHECK(r.columns() == std::vector<std::string>{"t", "x", "y"});
  CHECK(r.require("y") == 2);
  CHECK_FALSE(r.find("z").has_value());
  REQUIRE(r.next());
  CHECK(r[1] == 1.0);
  REQUIRE(r.next());
  CHECK(r.line() == 7);
  CHECK(r[1] == -1e-3);
  CHECK(r[2] == 3.0);
  REQUIRE(r.next());
  CHECK(r[0] == 1.0);
  CHECK_FALSE(r.next());
  CHECK(r.comments() == std::vector<std::string>{"# made by hand", "# second", "# mid"});
}

TEST_CASE("reader: long inputs cross buffer boundaries intact") {
  std::string text = "t,v\n";
  for (int i = 0; i < 300000; ++i) text += std::to_string(i) + "," + std::to_string(i * 0.25) + "\n";
  std::istringstream in(text);
  CsvReader r(in, "big.csv");
  r.require_increasing(0);
  int n = 0;
  while (r.next()) {
    REQUIRE(r[0] == n);
    REQUIRE(r[1] == n * 0.25);
    ++n;
  }
  CHECK(n == 300000);
}

TEST_CASE("reader: bad input names the place and what was expected") {
  CHECK(error_of("") == "prog: in.csv:1: empty input: expected a header line of column names");
  CHECK(error_of("# only a comment\n") .find("empty input") != std::string::npos);
  CHECK(error_of("1,2\n3,4\n") .find("looks like numbers") != std::string::npos);
  CHECK(error_of("t,x\n0,1\n1,abc\n") == "prog: in.csv:3:3: 'abc' in column 'x' is not a number");
  CHECK(error_of("t,x\n0,nan\n") == "prog: in.csv:2:3: NaN in column 'x': expected a finite number");
  CHECK(error_of("t,x\n0,inf\n") == "prog: in.csv:2:3: infinity in column 'x': expected a finite number");
  CHECK(error_of("t,x\n0\n") == "prog: in.csv:2:2: row has 1 values, expected 2 (t, x)");
  CHECK(error_of("t,x\n0,1,2\n") == "prog: in.csv:2:4: row has more than 2 values (t, x)");
  CHECK(error_of("t,x\n0,\n") == "prog: in.csv:2:3: empty cell in column 'x': expected a number");
  CHECK(error_of("t,x,x\n") == "prog: in.csv:1:5: column 'x' appears twice in the header");
  CHECK(error_of("t,x\n0,1\n0,2\n", true) == "prog: in.csv:3:1: 't' is 0 after 0: expected it to increase strictly");
  CHECK(error_of("a,b\n1,2\n", true) == "prog: in.csv: no column 't' in the input; it has: a, b");
}

TEST_CASE("reader: nan accepted when asked") {
  std::istringstream in("t,x\n0,nan\n");
  CsvReader r(in, "in.csv", CsvReader::Options{.allow_nonfinite = true});
  REQUIRE(r.next());
  CHECK(std::isnan(r[1]));
}

TEST_CASE("read_table: columns of a whole table") {
  std::istringstream in("# c\nt,x\n0,1\n1,4\n");
  const auto t = rig::io::read_table(in, "in.csv");
  CHECK(t.rows() == 2);
  CHECK(t.data[*t.find("x")][1] == 4.0);
  CHECK(t.comments.size() == 1);
}

namespace {
// a stream whose data arrives in pieces, like a live pipe: it counts how often the reader
// had to wait for more
struct PipeBuf : std::streambuf {
  std::vector<std::string> pieces;
  std::size_t next_piece = 0;
  int waits = 0;
  int_type underflow() override {
    ++waits;
    if (next_piece == pieces.size()) return traits_type::eof();
    std::string& p = pieces[next_piece++];
    setg(p.data(), p.data(), p.data() + p.size());
    return traits_type::to_int_type(p[0]);
  }
};
} // namespace

TEST_CASE("reader: a row is handed out as soon as its line has arrived") {
  PipeBuf buf;
  buf.pieces = {"t,x\n0,1\n", "1,2\n"};
  std::istream in(&buf);
  CsvReader r(in, "pipe");
  REQUIRE(r.next());
  CHECK(r[1] == 1.0);
  CHECK(buf.waits == 1); // the first piece only: it did not wait for the second to fill a chunk
  REQUIRE(r.next());
  CHECK(r[1] == 2.0);
  CHECK_FALSE(r.next());
}
