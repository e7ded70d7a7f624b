#pragma once
// Reads a fixture table of tests/unit/traj/fixtures (made by make_fixtures.m).
#include <fstream>
#include <string>

#include "rig/io/csv.hpp"

namespace rig::test {

inline rig::io::Table fixture(const std::string& name) {
  const std::string path = std::string(RIG_TRAJ_FIXTURES) + "/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open fixture " + path);
  return rig::io::read_table(in, path);
}

inline double column_value(const rig::io::Table& t, const std::string& column, std::size_t row) {
  const auto c = t.find(column);
  if (!c) throw std::runtime_error("fixture has no column " + column);
  return t.data[*c][row];
}

} // namespace rig::test
