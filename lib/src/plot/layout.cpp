// The layout of a figure (render.hpp): data ranges, margins that fit the tick labels, stacked
// panels sharing x, and equal scale for paths.
#include <algorithm>
#include <cmath>
#include <limits>

#include "style.hpp"
#include "rig/plot/font.hpp"
#include "rig/plot/render.hpp"

namespace rig::plot {

namespace {

// widen a range to take in values
void take(Range& r, bool& any, double v) {
  if (!any) r = {v, v}, any = true;
  r.lo = std::min(r.lo, v);
  r.hi = std::max(r.hi, v);
}

void take_all(Range& r, bool& any, const Values& values) {
  if (!values || values->empty()) return;
  const auto [lo, hi] = std::minmax_element(values->begin(), values->end());
  take(r, any, *lo);
  take(r, any, *hi);
}

double widest_label(const Ticks& ticks, double font) {
  double w = 0;
  for (double v : ticks.values) w = std::max(w, text_width_em(tick_label(v, ticks.step)) * font);
  return w;
}

// stretch the shorter range so that one unit is as long on both axes, about its middle
void equalize(Range& x, Range& y, double w, double h) {
  const double u = std::max(x.span() / w, y.span() / h);
  const double xm = (x.lo + x.hi) / 2, ym = (y.lo + y.hi) / 2;
  x = {xm - u * w / 2, xm + u * w / 2};
  y = {ym - u * h / 2, ym + u * h / 2};
}

} // namespace

std::vector<PanelLayout> layout(const Figure& figure, const Page& page) {
  std::vector<PanelLayout> out(figure.panels.size());
  if (out.empty()) return out;
  const bool paths = std::any_of(figure.panels.begin(), figure.panels.end(), [](const Panel& p) { return p.equal_scale; });

  // data ranges: x shared by all panels, y per panel
  Range x{};
  bool any_x = false;
  for (const auto& panel : figure.panels)
    for (const auto& s : panel.series) take_all(x, any_x, s.x);
  for (const auto& e : figure.events) take(x, any_x, e.x);
  x = padded(x, paths ? style::data_pad : 0.0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    Range y{};
    bool any_y = false;
    for (const auto& s : figure.panels[i].series) take_all(y, any_y, s.y);
    for (const auto& h : figure.panels[i].hlines) take(y, any_y, h.y);
    out[i].x = x;
    out[i].y = padded(y, style::data_pad);
  }

  // vertical: title, event labels, panels, x tick labels and x label
  double top = style::pad;
  if (!figure.title.empty()) top += style::title_font + 10;
  if (!figure.events.empty()) top += style::event_band;
  const double bottom = style::pad + style::label_font + 10 + style::tick_font + style::tick_length + 6;
  const double n = static_cast<double>(out.size());
  const double h = std::max(10.0, (page.height_px - top - bottom - style::panel_gap * (n - 1)) / n);

  // horizontal: the left margin fits the widest y tick label; equal scale changes the y range
  // and so the labels, so margin and ranges are settled together in a few rounds
  const std::vector<PanelLayout> data = out;
  double left = 0, w = 0;
  for (int round = 0; round < 3; ++round) {
    double widest = 0;
    for (auto& p : out) {
      p.y_ticks = nice_ticks(p.y, h / 25);
      widest = std::max(widest, widest_label(p.y_ticks, style::tick_font));
    }
    left = style::pad + style::label_font + 10 + widest + style::tick_length + 4;
    w = std::max(10.0, page.width_px - left - style::right_margin);
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (!figure.panels[i].equal_scale) continue;
      Range px = data[i].x, py = data[i].y;
      equalize(px, py, w, h);
      out[i].y = py;
      for (auto& q : out) q.x = px; // x stays shared
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].plot = {left, top + static_cast<double>(i) * (h + style::panel_gap), w, h};
    out[i].y_ticks = nice_ticks(out[i].y, h / 25);
  }
  for (auto& p : out) p.x_ticks = nice_ticks(p.x, w / 80);
  return out;
}

} // namespace rig::plot
