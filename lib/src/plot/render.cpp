// Drawing a figure with cairo (render.hpp): grid, markers, series decimated per pixel column,
// frame, ticks, labels, legend and title; then the page as SVG, PNG or PDF bytes.
#include "rig/plot/render.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <numbers>

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include "style.hpp"
#include "text.hpp"
#include "rig/io/error.hpp"
#include "rig/plot/decimate.hpp"
#include "rig/plot/font.hpp"

namespace rig::plot {

namespace {

void set_color(cairo_t* cr, Color c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

// a coordinate on the middle of a device pixel, so 1 px lines are sharp in a PNG
double crisp(double v, double scale) { return (std::floor(v * scale) + 0.5) / scale; }

void line(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
}

void dashes(cairo_t* cr, double on, double off) {
  const double d[] = {on, off};
  cairo_set_dash(cr, d, 2, 0);
}

// a series' dash pattern (round caps make a zero-length dash a dot)
void set_dash(cairo_t* cr, Dash dash) {
  switch (dash) {
    case Dash::solid: cairo_set_dash(cr, nullptr, 0, 0); return;
    case Dash::dashed: dashes(cr, 6, 4); return;
    case Dash::dotted: dashes(cr, 0, 4); return;
    case Dash::dash_dot: {
      const double d[] = {11, 4, 0.5, 4}; // long dashes, unlike a reference's, and dots
      cairo_set_dash(cr, d, 4, 0);
      return;
    }
  }
}

// a series' stroke: its colour and dash, round ends
void series_pen(cairo_t* cr, const Series& s) {
  set_color(cr, s.color);
  cairo_set_line_width(cr, style::line_width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  set_dash(cr, s.dash);
}

// grid lines at the ticks
void draw_grid(cairo_t* cr, const PanelLayout& p, double scale) {
  for (double v : p.x_ticks.values) line(cr, crisp(p.px(v), scale), p.plot.y, crisp(p.px(v), scale), p.plot.y + p.plot.h);
  for (double v : p.y_ticks.values) line(cr, p.plot.x, crisp(p.py(v), scale), p.plot.x + p.plot.w, crisp(p.py(v), scale));
  set_color(cr, style::grid);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
}

// one series: its points reduced to what each device pixel column shows; a series that comes
// down to one point (a one-row log) shows as a marker
void draw_series(cairo_t* cr, const Series& s, const PanelLayout& p, double scale) {
  if (!s.x || !s.y || s.x->empty() || s.y->empty()) return;
  const PixelMap map{p.x.lo, p.plot.x * scale, p.plot.w / p.x.span() * scale,
                     p.y.hi, p.plot.y * scale, -p.plot.h / p.y.span() * scale};
  const auto points = decimate(*s.x, *s.y, map);
  cairo_new_path(cr);
  if (points.size() == 1) {
    cairo_arc(cr, points[0].x / scale, points[0].y / scale, style::marker_radius, 0, 2 * std::numbers::pi);
    set_color(cr, s.color);
    cairo_fill(cr);
    return;
  }
  cairo_move_to(cr, points[0].x / scale, points[0].y / scale);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x / scale, points[i].y / scale);
  series_pen(cr, s);
  cairo_stroke(cr);
}

void draw_hlines(cairo_t* cr, const Panel& panel, const PanelLayout& p, double scale) {
  for (const auto& h : panel.hlines) {
    const double y = crisp(p.py(h.y), scale);
    line(cr, p.plot.x, y, p.plot.x + p.plot.w, y);
    set_color(cr, style::limit);
    cairo_set_line_width(cr, 1);
    dashes(cr, 5, 3);
    cairo_stroke(cr);
    const std::string label = fit_text_em(h.label, (p.plot.w - 8) / style::marker_font);
    draw_text(cr, label, p.plot.x + p.plot.w - 4, y - 4, style::marker_font, HAlign::right, VAlign::baseline, style::limit);
  }
}

// vertical markers where the state changes, under the series
void draw_event_lines(cairo_t* cr, const Figure& f, const PanelLayout& p, double scale) {
  if (f.events.empty()) return;
  for (const auto& e : f.events) {
    const double x = crisp(p.px(e.x), scale);
    line(cr, x, p.plot.y, x, p.plot.y + p.plot.h);
  }
  set_color(cr, style::marker);
  cairo_set_line_width(cr, 1);
  dashes(cr, 3, 3);
  cairo_stroke(cr);
}

// their labels in rows above the top panel, each marker's line carried up to its label's row
void draw_event_labels(cairo_t* cr, const Figure& f, const FigureLayout& l, double scale) {
  const auto& top = l.panels.front();
  for (const auto& e : l.event_labels) {
    if (e.baseline >= top.plot.y - 5) continue; // the first row needs no leader
    const double x = crisp(top.px(f.events[e.event].x), scale);
    line(cr, x, top.plot.y, x, e.baseline + 2);
  }
  set_color(cr, style::marker);
  cairo_set_line_width(cr, 1);
  dashes(cr, 1, 2);
  cairo_stroke(cr);
  for (const auto& e : l.event_labels)
    draw_text(cr, e.text, e.x, e.baseline, style::marker_font, HAlign::left, VAlign::baseline, style::marker);
}

// frame, tick marks, tick labels (x only under the bottom panel)
void draw_axes(cairo_t* cr, const PanelLayout& p, bool bottom, double scale) {
  const double x0 = crisp(p.plot.x, scale), y0 = crisp(p.plot.y, scale);
  const double x1 = crisp(p.plot.x + p.plot.w, scale), y1 = crisp(p.plot.y + p.plot.h, scale);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  for (double v : p.x_ticks.values) line(cr, crisp(p.px(v), scale), y1, crisp(p.px(v), scale), y1 + style::tick_length);
  for (double v : p.y_ticks.values) line(cr, x0 - style::tick_length, crisp(p.py(v), scale), x0, crisp(p.py(v), scale));
  set_color(cr, style::frame);
  cairo_set_line_width(cr, 1);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_stroke(cr);
  const auto y_labels = tick_labels(p.y_ticks);
  for (std::size_t i = 0; i < y_labels.size(); ++i)
    draw_text(cr, y_labels[i], x0 - style::tick_length - 4, p.py(p.y_ticks.values[i]), style::tick_font, HAlign::right,
              VAlign::middle, style::ink);
  if (!bottom) return;
  const auto x_labels = tick_labels(p.x_ticks);
  for (std::size_t i = 0; i < x_labels.size(); ++i)
    draw_text(cr, x_labels[i], p.px(p.x_ticks.values[i]), y1 + style::tick_length + 4, style::tick_font, HAlign::center,
              VAlign::top, style::ink);
}

// the legend box as laid out: a line sample and a label per place, column by column
void draw_legend(cairo_t* cr, const Panel& panel, const LegendLayout& l) {
  if (l.box.w <= 0) return;
  cairo_rectangle(cr, l.box.x, l.box.y, l.box.w, l.box.h);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_fill_preserve(cr);
  set_color(cr, style::grid);
  cairo_set_line_width(cr, 1);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_stroke(cr);
  using namespace style;
  auto place = [&](std::size_t i, double& x, double& cy) {
    x = l.box.x + legend_inner + l.column_w * static_cast<double>(i / static_cast<std::size_t>(l.rows));
    cy = l.box.y + legend_inner + legend_row * static_cast<double>(i % static_cast<std::size_t>(l.rows)) + tick_font * 0.35;
  };
  double x = 0, cy = 0;
  for (std::size_t i = 0; i < l.series.size(); ++i) {
    const auto& s = panel.series[l.series[i]];
    place(i, x, cy);
    if (s.x && s.x->size() == 1) {
      // a series of one point is a marker in the plot, and so in the legend
      cairo_arc(cr, x + legend_sample / 2, cy, marker_radius, 0, 2 * std::numbers::pi);
      set_color(cr, s.color);
      cairo_fill(cr);
    } else {
      line(cr, x, cy, x + legend_sample, cy);
      series_pen(cr, s);
      cairo_stroke(cr);
    }
    draw_text(cr, l.labels[i], x + legend_sample + legend_gap, cy, tick_font, HAlign::left, VAlign::middle, ink);
  }
  if (l.more == 0) return;
  place(l.series.size(), x, cy);
  draw_text(cr, fmt::format("+{} more", l.more), x, cy, tick_font, HAlign::left, VAlign::middle, ink);
}

void draw(cairo_t* cr, const Figure& f, const Page& page, double scale) {
  set_color(cr, style::background);
  cairo_paint(cr);
  const FigureLayout l = layout(f, page);
  const auto& panels = l.panels;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const auto& panel = f.panels[i];
    const auto& p = panels[i];
    cairo_save(cr);
    cairo_rectangle(cr, p.plot.x, p.plot.y, p.plot.w, p.plot.h);
    cairo_clip(cr);
    if (panel.grid) draw_grid(cr, p, scale);
    draw_event_lines(cr, f, p, scale);
    for (const auto& s : panel.series) draw_series(cr, s, p, scale);
    cairo_restore(cr);
    draw_hlines(cr, panel, p, scale);
    draw_axes(cr, p, i + 1 == panels.size(), scale);
    draw_text(cr, p.y_label, style::pad + style::label_font * cap_height_em, p.plot.y + p.plot.h / 2, style::label_font,
              HAlign::center, VAlign::baseline, style::ink, -std::numbers::pi / 2);
  }
  // legends over everything in their panel
  for (std::size_t i = 0; i < panels.size(); ++i) draw_legend(cr, f.panels[i], panels[i].legend);
  if (panels.empty()) return;
  if (!f.events.empty()) draw_event_labels(cr, f, l, scale);
  const auto& last = panels.back();
  draw_text(cr, l.x_label, last.plot.x + last.plot.w / 2, page.height_px - style::pad - 3, style::label_font, HAlign::center,
            VAlign::baseline, style::ink);
  if (!l.title.empty())
    draw_text(cr, l.title, page.width_px / 2, style::pad, style::title_font, HAlign::center, VAlign::top, style::ink);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) fail_operation(fmt::format("cannot draw the {}: {}", what, cairo_status_to_string(status)));
}

// a PDF names the time it was made; SOURCE_DATE_EPOCH (reproducible-builds.org) fixes it
void set_pdf_date(cairo_surface_t* pdf) {
  const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
  if (epoch == nullptr || *epoch == '\0') return;
  char* end = nullptr;
  const long long seconds = std::strtoll(epoch, &end, 10);
  if (*end != '\0' || seconds < 0) return;
  const std::time_t t = static_cast<std::time_t>(seconds);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATE_DATE, date);
}

// cairo names the SVG's top group after a process-wide surface counter ("surface6" for the
// sixth surface made); a fixed name keeps the bytes the same however many came before
void name_svg_group(std::string& svg) {
  const std::string head = "<g id=\"surface";
  const auto at = svg.find(head);
  if (at == std::string::npos) return;
  const auto end = svg.find('"', at + head.size());
  if (end == std::string::npos) return;
  svg.replace(at, end - at, "<g id=\"figure");
}

} // namespace

std::string render(const Figure& figure, const Page& page, Format format) {
  std::string bytes;
  SurfacePtr surface;
  double scale = 1; // device pixels per CSS px, for the decimation and crisp lines
  switch (format) {
    case Format::svg:
      surface.reset(cairo_svg_surface_create_for_stream(append, &bytes, page.width_px, page.height_px));
      cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
      break;
    case Format::pdf:
      // PDF pages are measured in points (1/72 in): 0.75 pt per CSS px
      surface.reset(cairo_pdf_surface_create_for_stream(append, &bytes, page.width_px * 0.75, page.height_px * 0.75));
      set_pdf_date(surface.get());
      break;
    case Format::png: {
      scale = page.dpi / 96.0;
      const int w = static_cast<int>(std::lround(page.width_px * scale));
      const int h = static_cast<int>(std::lround(page.height_px * scale));
      surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
      break;
    }
  }
  check(cairo_surface_status(surface.get()), "page");
  {
    ContextPtr cr(cairo_create(surface.get()));
    if (format == Format::pdf) cairo_scale(cr.get(), 0.75, 0.75);
    if (format == Format::png) cairo_scale(cr.get(), scale, scale);
    draw(cr.get(), figure, page, scale);
    check(cairo_status(cr.get()), "figure");
  }
  if (format == Format::png) check(cairo_surface_write_to_png_stream(surface.get(), append, &bytes), "PNG");
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), "page");
  if (format == Format::svg) name_svg_group(bytes);
  return bytes;
}

} // namespace rig::plot
