// The terminal preview (preview.hpp): series drawn as braille dots, 2 x 4 per character cell.
#include "rig/plot/preview.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "rig/plot/axis.hpp"
#include "rig/plot/decimate.hpp"

namespace rig::plot {

namespace {

constexpr int label_width = 10; // y range labels

// the ends of a range as labels of one axis, to a tenth of a nice step of a quarter span
std::vector<std::string> range_labels(Range r) {
  const double step = nice_step(r.span() / 4) / 10;
  return tick_labels({step, {std::round(r.lo / step) * step, std::round(r.hi / step) * step}});
}

// a canvas of braille cells; each dot one bit, each cell the colour of the last series on it
struct Canvas {
  int cols, rows;
  std::vector<std::uint8_t> bits;
  std::vector<int> color; // index into the panel's series, -1 for none
  Canvas(int c, int r) : cols(c), rows(r), bits(static_cast<std::size_t>(c * r), 0), color(bits.size(), -1) {}

  void dot(int x, int y, int series) {
    if (x < 0 || y < 0 || x >= cols * 2 || y >= rows * 4) return;
    // braille dot numbering: the left column is bits 0,1,2,6, the right 3,4,5,7, top to bottom
    static constexpr std::uint8_t bit[2][4] = {{0x01, 0x02, 0x04, 0x40}, {0x08, 0x10, 0x20, 0x80}};
    const auto i = static_cast<std::size_t>((y / 4) * cols + x / 2);
    bits[i] |= bit[x % 2][y % 4];
    if (series >= 0) color[i] = series;
  }

  // a straight line of dots between two points
  void segment(PixelPoint a, PixelPoint b, int series) {
    const double steps = std::max({std::fabs(b.x - a.x), std::fabs(b.y - a.y), 1.0});
    for (int k = 0; k <= static_cast<int>(steps); ++k) {
      const double f = k / steps;
      dot(static_cast<int>(std::lround(a.x + (b.x - a.x) * f)), static_cast<int>(std::lround(a.y + (b.y - a.y) * f)), series);
    }
  }
};

void append_utf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xc0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3f));
  } else {
    out += static_cast<char>(0xe0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (c & 0x3f));
  }
}

std::string paint(const std::string& text, Color c, bool color) {
  if (!color) return text;
  return fmt::format("\x1b[38;2;{};{};{}m{}\x1b[0m", std::lround(c.r * 255), std::lround(c.g * 255), std::lround(c.b * 255), text);
}

// the number of characters of UTF-8 text (for alignment)
int length(const std::string& s) {
  return static_cast<int>(std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xc0) != 0x80; }));
}

std::string fit(const std::string& s, int width, bool right) {
  const int pad = std::max(0, width - length(s));
  return right ? std::string(static_cast<std::size_t>(pad), ' ') + s : s + std::string(static_cast<std::size_t>(pad), ' ');
}

// text cut to `width` characters, ending in "…" when cut
std::string cut(const std::string& s, int width) {
  if (length(s) <= width) return s;
  std::string out;
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool starts = (static_cast<unsigned char>(s[i]) & 0xc0) != 0x80;
    if (starts && ++n > width - 1) break;
    out += s[i];
  }
  return out + "\u2026";
}

// a panel's legend line within `width` characters: its y label (at most half the line), then
// as many series as fit, then "+N more" for the rest
std::string legend_line(const Panel& panel, int width, bool color) {
  std::string line = cut(panel.y_label, std::max(8, width / 2));
  int used = length(line);
  const std::size_t n = panel.series.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = panel.series[i];
    const int entry = 5 + length(s.label);
    const std::string more = fmt::format("  +{} more", n - i);
    // room for this entry, and for "+N more" after it unless it is the last
    const int after = i + 1 < n ? length(fmt::format("  +{} more", n - i - 1)) : 0;
    if (used + entry + after > width) {
      if (used + length(more) <= width) line += more;
      break;
    }
    line += "  " + paint("\u2501\u2501", s.color, color) + " " + s.label;
    used += entry;
  }
  return line;
}

void take(Range& r, bool& any, const Values& v) {
  if (!v || v->empty()) return;
  const auto [lo, hi] = std::minmax_element(v->begin(), v->end());
  if (!any) r = {*lo, *hi}, any = true;
  r.lo = std::min(r.lo, *lo);
  r.hi = std::max(r.hi, *hi);
}

} // namespace

std::string preview(const Figure& f, const TextPage& page) {
  std::string out;
  if (f.panels.empty()) return out;
  const int n = static_cast<int>(f.panels.size());
  const int cols = std::max(10, page.columns - label_width - 1);
  const int spare = page.rows - 2 - (f.title.empty() ? 0 : 1) - n; // x axis and labels, title, legends
  const int rows = std::max(3, spare / n);
  if (!f.title.empty()) out += fit(f.title, (page.columns + length(f.title)) / 2, true) + "\n";

  Range x{};
  bool any_x = false;
  for (const auto& p : f.panels)
    for (const auto& s : p.series) take(x, any_x, s.x);
  for (const auto& p : f.panels) {
    if (!p.equal_scale) continue;
    x = padded(x, 0.05);
    break;
  }
  x = padded(x, 0);
  for (const auto& panel : f.panels) {
    Range y{};
    bool any_y = false;
    for (const auto& s : panel.series) take(y, any_y, s.y);
    for (const auto& h : panel.hlines) y = {std::min(y.lo, h.y), std::max(y.hi, h.y)};
    y = padded(y, 0.05);
    const double w = cols * 2 - 1, h = rows * 4 - 1;
    if (panel.equal_scale) {
      // braille dots are about square: equal units per dot on both axes
      const double u = std::max(x.span() / w, y.span() / h);
      const double xm = (x.lo + x.hi) / 2, ym = (y.lo + y.hi) / 2;
      x = {xm - u * w / 2, xm + u * w / 2};
      y = {ym - u * h / 2, ym + u * h / 2};
    }
    Canvas canvas(cols, rows);
    const PixelMap map{x.lo, 0, w / x.span(), y.hi, 0, -h / y.span()};
    // markers first, dotted, so series draw over them
    for (const auto& e : f.events)
      for (int k = 0; k < rows * 4; k += 2) canvas.dot(static_cast<int>(std::lround(map(e.x, y.lo).x)), k, -1);
    for (const auto& hl : panel.hlines)
      for (int k = 0; k < cols * 2; k += 2) canvas.dot(k, static_cast<int>(std::lround(map(x.lo, hl.y).y)), -1);
    for (std::size_t si = 0; si < panel.series.size(); ++si) {
      const auto& s = panel.series[si];
      if (!s.x || s.x->empty()) continue;
      const auto pts = decimate(*s.x, *s.y, map);
      for (std::size_t i = 0; i < pts.size(); ++i) canvas.segment(pts[i], pts[i == 0 ? 0 : i - 1], static_cast<int>(si));
    }
    // the legend line, then the canvas with the y range on the left
    out += legend_line(panel, page.columns, page.color) + "\n";
    const auto y_ends = range_labels(y);
    for (int r = 0; r < rows; ++r) {
      std::string label = r == 0 ? y_ends[1] : r == rows - 1 ? y_ends[0] : "";
      out += fit(label, label_width - 1, true) + " " + (r == 0 || r == rows - 1 ? "┤" : "│");
      // cells in runs of one colour, each run painted once
      std::string run;
      int run_color = -1;
      auto flush = [&] {
        out += run_color >= 0 ? paint(run, panel.series[static_cast<std::size_t>(run_color)].color, page.color) : run;
        run.clear();
      };
      for (int c = 0; c < cols; ++c) {
        const auto i = static_cast<std::size_t>(r * cols + c);
        const int color = canvas.bits[i] == 0 ? -1 : canvas.color[i];
        if (color != run_color) flush(), run_color = color;
        if (canvas.bits[i] == 0) run += ' ';
        else append_utf8(run, 0x2800 + canvas.bits[i]);
      }
      flush();
      out += "\n";
    }
  }
  // the x axis under the bottom panel, its range and its label
  out += std::string(label_width, ' ') + "└";
  for (int c = 0; c < cols; ++c) out += "─";
  out += "\n";
  const auto x_ends = range_labels(x);
  const std::string &lo = x_ends[0], &hi = x_ends[1];
  const int middle = cols - length(lo) - length(hi);
  const std::string name = length(f.x_label) < middle - 2 ? f.x_label : "";
  const int left_gap = (middle - length(name)) / 2;
  out += std::string(label_width + 1, ' ') + lo + std::string(static_cast<std::size_t>(std::max(0, left_gap)), ' ') + name +
         std::string(static_cast<std::size_t>(std::max(1, middle - left_gap - length(name))), ' ') + hi + "\n";
  return out;
}

TextPage terminal_page() {
  TextPage page;
  winsize ws{};
  if (::ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 && ws.ws_row > 0) {
    page.columns = ws.ws_col;
    page.rows = std::min<int>(ws.ws_row - 1, 40);
  }
  page.color = true;
  return page;
}

} // namespace rig::plot
