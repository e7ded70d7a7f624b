#include <doctest/doctest.h>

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
  w.comments(std::vector<std::string>{"# from upstream"}, "# prog 0.1.0 --flag");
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

TEST_CASE("writer: a run that throws before finish leaves nothing") {
  std::ostringstream out;
  {
    CsvWriter w(out);
    w.header({"a"});
    w.row({1.0});
  }
  CHECK(out.str().empty());
}
