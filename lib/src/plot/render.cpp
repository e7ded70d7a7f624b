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

// grid lines at the ticks
void draw_grid(cairo_t* cr, const PanelLayout& p, double scale) {
  for (double v : p.x_ticks.values) line(cr, crisp(p.px(v), scale), p.plot.y, crisp(p.px(v), scale), p.plot.y + p.plot.h);
  for (double v : p.y_ticks.values) line(cr, p.plot.x, crisp(p.py(v), scale), p.plot.x + p.plot.w, crisp(p.py(v), scale));
  set_color(cr, style::grid);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
}

// one series: its points reduced to what each device pixel column shows
void draw_series(cairo_t* cr, const Series& s, const PanelLayout& p, double scale) {
  if (!s.x || !s.y || s.x->empty()) return;
  const PixelMap map{p.x.lo, p.plot.x * scale, p.plot.w / p.x.span() * scale,
                     p.y.hi, p.plot.y * scale, -p.plot.h / p.y.span() * scale};
  const auto points = decimate(*s.x, *s.y, map);
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x / scale, points[0].y / scale);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x / scale, points[i].y / scale);
  // a single point shows as a dot
  if (points.size() == 1) cairo_rel_line_to(cr, 0, 0);
  set_color(cr, s.color);
  cairo_set_line_width(cr, style::line_width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (s.dashed) dashes(cr, 6, 4);
  else cairo_set_dash(cr, nullptr, 0, 0);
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
    draw_text(cr, h.label, p.plot.x + p.plot.w - 4, y - 4, style::marker_font, HAlign::right, VAlign::baseline, style::limit);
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

// their labels above the top panel, each where it does not overlap the one before
void draw_event_labels(cairo_t* cr, const Figure& f, const PanelLayout& top) {
  double free_from = -1e300;
  for (const auto& e : f.events) {
    const double x = top.px(e.x);
    if (x < free_from) continue;
    draw_text(cr, e.label, x + 2, top.plot.y - 4, style::marker_font, HAlign::left, VAlign::baseline, style::marker);
    free_from = x + 2 + text_width(e.label, style::marker_font) + 6;
  }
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
  for (double v : p.y_ticks.values)
    draw_text(cr, tick_label(v, p.y_ticks.step), x0 - style::tick_length - 4, p.py(v), style::tick_font, HAlign::right,
              VAlign::middle, style::ink);
  if (!bottom) return;
  for (double v : p.x_ticks.values)
    draw_text(cr, tick_label(v, p.x_ticks.step), p.px(v), y1 + style::tick_length + 4, style::tick_font, HAlign::center,
              VAlign::top, style::ink);
}

// the legend box in a corner of the plot area
void draw_legend(cairo_t* cr, const Panel& panel, const PanelLayout& p) {
  if (!panel.legend || panel.series.size() < 2) return;
  const double row = style::tick_font + 5, sample = 22, gap = 6, inner = 6;
  double widest = 0;
  for (const auto& s : panel.series) widest = std::max(widest, text_width(s.label, style::tick_font));
  const double w = inner + sample + gap + widest + inner;
  const double h = inner + row * static_cast<double>(panel.series.size()) - 5 + inner;
  // the corner where the box hides the fewest points (top right first, on a tie)
  double x = 0, y = 0;
  std::size_t fewest = SIZE_MAX;
  for (int corner = 0; corner < 4; ++corner) {
    const double cx = corner % 2 == 0 ? p.plot.x + p.plot.w - w - 8 : p.plot.x + 8;
    const double cy = corner < 2 ? p.plot.y + 8 : p.plot.y + p.plot.h - h - 8;
    std::size_t hidden = 0;
    for (const auto& s : panel.series) {
      if (!s.x || !s.y) continue;
      const std::size_t n = std::min(s.x->size(), s.y->size()), stride = std::max<std::size_t>(1, n / 4000);
      for (std::size_t i = 0; i < n; i += stride) {
        const double px = p.px((*s.x)[i]), py = p.py((*s.y)[i]);
        hidden += px >= cx && px <= cx + w && py >= cy && py <= cy + h;
      }
    }
    if (hidden < fewest) fewest = hidden, x = cx, y = cy;
  }
  cairo_rectangle(cr, x, y, w, h);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_fill_preserve(cr);
  set_color(cr, style::grid);
  cairo_set_line_width(cr, 1);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_stroke(cr);
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    const auto& s = panel.series[i];
    const double cy = y + inner + row * static_cast<double>(i) + style::tick_font * 0.35;
    line(cr, x + inner, cy, x + inner + sample, cy);
    set_color(cr, s.color);
    cairo_set_line_width(cr, style::line_width);
    if (s.dashed) dashes(cr, 6, 4);
    else cairo_set_dash(cr, nullptr, 0, 0);
    cairo_stroke(cr);
    draw_text(cr, s.label, x + inner + sample + gap, cy, style::tick_font, HAlign::left, VAlign::middle, style::ink);
  }
}

void draw(cairo_t* cr, const Figure& f, const Page& page, double scale) {
  set_color(cr, style::background);
  cairo_paint(cr);
  const auto panels = layout(f, page);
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
    draw_text(cr, panel.y_label, style::pad + style::label_font * cap_height_em, p.plot.y + p.plot.h / 2, style::label_font,
              HAlign::center, VAlign::baseline, style::ink, -std::numbers::pi / 2);
  }
  // legends over everything in their panel
  for (std::size_t i = 0; i < panels.size(); ++i) draw_legend(cr, f.panels[i], panels[i]);
  if (panels.empty()) return;
  if (!f.events.empty()) draw_event_labels(cr, f, panels.front());
  const auto& last = panels.back();
  draw_text(cr, f.x_label, last.plot.x + last.plot.w / 2, page.height_px - style::pad - 3, style::label_font, HAlign::center,
            VAlign::baseline, style::ink);
  if (!f.title.empty())
    draw_text(cr, f.title, page.width_px / 2, style::pad, style::title_font, HAlign::center, VAlign::top, style::ink);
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
