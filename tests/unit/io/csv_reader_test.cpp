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

TEST_CASE("reader: a UTF-8 byte-order mark is not part of the first column's name") {
  std::istringstream in("\xEF\xBB\xBFt,v\n0,1\n");
  CsvReader r(in, "in.csv");
  CHECK(r.columns() == std::vector<std::string>{"t", "v"});
  // also before a leading comment, and the decreasing t is then seen
  CHECK(error_of("\xEF\xBB\xBF# made by a spreadsheet\nt,v\n1,0\n0,0\n", true).find("expected it to increase strictly") !=
        std::string::npos);
  // only at the very start: a mark later is a bad name character, kept as written
  std::istringstream later("a,\xEF\xBB\xBF" "b\n1,2\n");
  CsvReader r2(later, "in.csv");
  CHECK(r2.columns()[1] == "\xEF\xBB\xBF" "b");
}

TEST_CASE("reader: quoted column names and quoted numbers") {
  std::istringstream in("\"t\", \"v, the speed\",\"say \"\"hi\"\"\"\n\"0.5\",2, \"3\" \n");
  CsvReader r(in, "in.csv");
  CHECK(r.columns() == std::vector<std::string>{"t", "v, the speed", "say \"hi\""});
  REQUIRE(r.next());
  CHECK(r[0] == 0.5);
  CHECK(r[1] == 2.0);
  CHECK(r[2] == 3.0);
  CHECK(error_of("\"t,v\n0\n").find("in.csv:1:1: unterminated quote in the header") != std::string::npos);
  CHECK(error_of("\"t\"x,v\n0,1\n").find("in.csv:1:4: unexpected text after a quoted column name") != std::string::npos);
  CHECK(error_of("t,v\n\"0,1\n").find("in.csv:2:3: unterminated quote in column 't'") != std::string::npos);
  CHECK(error_of("t\n\"\"\n").find("empty cell in column 't'") != std::string::npos);
}

TEST_CASE("reader: comments after the header are handed out where they stood") {
  std::istringstream in("# before\nt\n0\n# between\n1\n# after\n");
  CsvReader r(in, "in.csv");
  auto first = r.take_comments();
  REQUIRE(first.size() == 1);
  CHECK(first[0] == "# before");
  REQUIRE(r.next());
  CHECK(r.take_comments().empty());
  REQUIRE(r.next());
  auto mid = r.take_comments();
  REQUIRE(mid.size() == 1);
  CHECK(mid[0] == "# between");
  CHECK_FALSE(r.next());
  auto last = r.take_comments();
  REQUIRE(last.size() == 1);
  CHECK(last[0] == "# after");
  CHECK(r.comments().size() == 3);
}

TEST_CASE("reader: a number beyond a double is out of range; one below the smallest reads as 0") {
  CHECK(error_of("t,x\n0,1e400\n") == "prog: in.csv:2:3: '1e400' in column 'x' is out of the range of a double");
  CHECK(error_of("t,x\n0,-1e400\n").find("'-1e400' in column 'x' is out of the range") != std::string::npos);
  std::istringstream in("x\n1e-400\n4.9e-324\n");
  CsvReader r(in, "in.csv");
  REQUIRE(r.next());
  CHECK(r[0] == 0.0);
  REQUIRE(r.next());
  CHECK(r[0] == 4.9e-324);
}

TEST_CASE("reader: a huge cell or name is clipped in the message") {
  const std::string cell(1 << 20, 'z');
  const auto message = error_of("t,x\n0," + cell + "\n");
  CHECK(message.size() < 160);
  CHECK(message.find("(1048576 characters)") != std::string::npos);
  const auto twice = error_of(cell + "," + cell + "\n0,1\n");
  CHECK(twice.size() < 160);
}
