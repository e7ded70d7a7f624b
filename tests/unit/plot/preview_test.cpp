// The terminal preview: braille dots where the series is, its ranges and labels around it.
#include <doctest/doctest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "rig/plot/preview.hpp"

using namespace rig::plot;

namespace {
std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
// the column (in characters) of the first braille cell of a line, or -1
int first_braille(const std::string& line) {
  int col = 0;
  for (std::size_t i = 0; i < line.size();) {
    const auto c = static_cast<unsigned char>(line[i]);
    const std::size_t len = c < 0x80 ? 1 : c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : 2;
    if (len == 3 && c == 0xe2 && static_cast<unsigned char>(line[i + 1]) >= 0xa0 && static_cast<unsigned char>(line[i + 1]) <= 0xa3)
      return col;
    i += len;
    ++col;
  }
  return -1;
}
} // namespace

TEST_CASE("a rising ramp runs from the bottom left to the top right") {
  Figure f;
  Panel p;
  std::vector<double> x, y;
  for (int i = 0; i <= 200; ++i) x.push_back(i), y.push_back(i);
  p.y_label = "y [m]";
  p.series.push_back({"y", std::make_shared<const std::vector<double>>(x), std::make_shared<const std::vector<double>>(y), palette(0)});
  f.panels.push_back(p);
  f.x_label = "t [s]";
  const auto out = lines(preview(f, TextPage{60, 20, false}));
  // legend, canvas rows, axis, x labels
  REQUIRE(out.size() == 20);
  CHECK(out[0].find("y [m]") == 0);
  CHECK(out.back().find("t [s]") != std::string::npos);
  CHECK(out.back().find("200") != std::string::npos);
  // the first dot of each canvas row moves left going down
  int last = 1000;
  int rows_with_dots = 0;
  for (std::size_t r = 1; r + 2 < out.size(); ++r) {
    const int c = first_braille(out[r]);
    if (c < 0) continue;
    CHECK(c <= last);
    last = c;
    ++rows_with_dots;
  }
  CHECK(rows_with_dots >= 15);
  // no escape codes unless asked
  CHECK(preview(f, TextPage{60, 20, false}).find('\x1b') == std::string::npos);
  CHECK(preview(f, TextPage{60, 20, true}).find("\x1b[38;2;") != std::string::npos);
}

TEST_CASE("a legend of many series stays within the terminal's width, with +N more") {
  Figure f;
  Panel p;
  auto v = std::make_shared<const std::vector<double>>(std::vector<double>{0, 1, 2});
  std::string y_label;
  for (int k = 0; k < 41; ++k) {
    p.series.push_back({fmt::format("channel_{}", k), v, v, palette(static_cast<std::size_t>(k))});
    y_label += fmt::format("channel_{}, ", k);
  }
  p.y_label = y_label;
  f.panels.push_back(p);
  f.x_label = "t [s]";
  for (const int columns : {40, 80, 200}) {
    const auto out = lines(preview(f, TextPage{columns, 20, false}));
    INFO("columns " << columns);
    for (const auto& l : out) {
      INFO(l);
      const auto chars = std::count_if(l.begin(), l.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xc0) != 0x80; });
      CHECK(chars <= columns);
    }
    CHECK(out[0].find("more") != std::string::npos);
  }
}
