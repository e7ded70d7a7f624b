// The layout of a figure (render.hpp): data ranges, margins that fit the tick labels, stacked
// panels sharing x, equal scale for paths, rows of event labels, texts cut to their places.
#include <algorithm>
#include <cmath>
#include <limits>

#include "style.hpp"
#include "rig/plot/font.hpp"
#include "rig/plot/label_rows.hpp"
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
  for (const auto& l : tick_labels(ticks)) w = std::max(w, text_width_em(l) * font);
  return w;
}

std::string fit(std::string_view text, double size, double max_px) { return fit_text_em(text, max_px / size); }

// stretch the shorter range so that one unit is as long on both axes, about its middle
void equalize(Range& x, Range& y, double w, double h) {
  const double u = std::max(x.span() / w, y.span() / h);
  const double xm = (x.lo + x.hi) / 2, ym = (y.lo + y.hi) / 2;
  x = {xm - u * w / 2, xm + u * w / 2};
  y = {ym - u * h / 2, ym + u * h / 2};
}

// x ticks about 80 px apart, fewer when their labels would come closer than 20 px
Ticks x_ticks_for(Range x, double w) {
  double target = w / 80;
  Ticks t = nice_ticks(x, target);
  for (int round = 0; round < 12 && t.values.size() > 2; ++round) {
    if (widest_label(t, style::tick_font) + 20 <= t.step / x.span() * w) break;
    target *= 0.7;
    t = nice_ticks(x, target);
  }
  return t;
}

// how far the last x tick label, centred on its tick, would pass the page's right edge
double right_overshoot(const Ticks& t, Range x, double left, double w, double page_w) {
  if (t.values.empty()) return 0;
  const auto labels = tick_labels(t);
  const double px = left + (t.values.back() - x.lo) / x.span() * w;
  return px + text_width_em(labels.back()) * style::tick_font / 2 - (page_w - 4);
}

// the panels' ranges, ticks and plot areas, below `top`
std::vector<PanelLayout> panels_below(const Figure& figure, const Page& page, double top) {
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

  // vertical: panels, x tick labels and x label
  const double bottom = style::pad + style::label_font + 10 + style::tick_font + style::tick_length + 6;
  const double n = static_cast<double>(out.size());
  const double h = std::max(10.0, (page.height_px - top - bottom - style::panel_gap * (n - 1)) / n);

  // horizontal: the left margin fits the widest y tick label; equal scale changes the y range
  // and so the labels, so margin and ranges are settled together in a few rounds
  // the right margin grows when the last x tick label would pass the page's edge
  const std::vector<PanelLayout> data = out;
  double left = 0, w = 0, right = style::right_margin;
  for (int round = 0; round < 3; ++round) {
    double widest = 0;
    for (auto& p : out) {
      p.y_ticks = nice_ticks(p.y, h / 25);
      widest = std::max(widest, widest_label(p.y_ticks, style::tick_font));
    }
    left = style::pad + style::label_font + 10 + widest + style::tick_length + 4;
    w = std::max(10.0, page.width_px - left - right);
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (!figure.panels[i].equal_scale) continue;
      Range px = data[i].x, py = data[i].y;
      equalize(px, py, w, h);
      out[i].y = py;
      for (auto& q : out) q.x = px; // x stays shared
    }
    const double over = right_overshoot(x_ticks_for(out[0].x, w), out[0].x, left, w, page.width_px);
    if (over > 0) right += over;
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].plot = {left, top + static_cast<double>(i) * (h + style::panel_gap), w, h};
    out[i].y_ticks = nice_ticks(out[i].y, h / 25);
  }
  for (auto& p : out) p.x_ticks = x_ticks_for(p.x, w);
  return out;
}

// the event labels in rows above the top panel, each at most half the plot wide
std::vector<EventLabelLayout> event_labels(const Figure& figure, const PanelLayout& top, int& rows) {
  std::vector<std::string> texts;
  std::vector<LabelWant> wants;
  for (const auto& e : figure.events) {
    texts.push_back(fit(e.label, style::marker_font, top.plot.w / 2));
    wants.push_back({top.px(e.x), text_width_em(texts.back()) * style::marker_font});
  }
  const auto places = place_labels(wants, top.plot.x, top.plot.x + top.plot.w, style::event_rows, 3);
  rows = rows_used(places);
  std::vector<EventLabelLayout> out;
  for (std::size_t i = 0; i < places.size(); ++i)
    if (places[i].row >= 0 && !texts[i].empty())
      out.push_back({i, texts[i], places[i].left, top.plot.y - 4 - places[i].row * style::event_band});
  return out;
}

} // namespace

FigureLayout layout(const Figure& figure, const Page& page) {
  FigureLayout out;
  // vertical: title, rows of event labels (as many as the labels need), then the panels
  const double title_h = figure.title.empty() ? 0 : style::title_font + 10;
  int rows = figure.events.empty() ? 0 : 1;
  for (;;) {
    out.panels = panels_below(figure, page, style::pad + title_h + rows * style::event_band);
    if (out.panels.empty() || figure.events.empty()) break;
    int used = 0;
    out.event_labels = event_labels(figure, out.panels.front(), used);
    if (used <= rows) break;
    rows = used;
  }
  for (std::size_t i = 0; i < out.panels.size(); ++i) {
    auto& p = out.panels[i];
    p.y_label = fit(figure.panels[i].y_label, style::label_font, p.plot.h);
    p.legend = legend_layout(figure.panels[i], p);
  }
  out.title = fit(figure.title, style::title_font, page.width_px - 2 * style::pad);
  out.x_label = out.panels.empty() ? figure.x_label : fit(figure.x_label, style::label_font, out.panels.back().plot.w);
  return out;
}

} // namespace rig::plot
