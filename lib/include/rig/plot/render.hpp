#pragma once
// The cairo renderer of a figure: layout (where each panel's axes go) and drawing to SVG, PNG
// or PDF bytes.
#include <string>
#include <vector>

#include "rig/plot/axis.hpp"
#include "rig/plot/figure.hpp"

namespace rig::plot {

//! A rectangle in CSS pixels (1/96 in), y down.
struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
};

//! Where one panel goes: its plot area and the ranges and ticks of its axes.
struct PanelLayout {
  Rect plot;
  Range x, y;
  Ticks x_ticks, y_ticks;
  //! The pixel position of a data point (y down).
  [[nodiscard]] double px(double x_value) const { return plot.x + (x_value - x.lo) / x.span() * plot.w; }
  [[nodiscard]] double py(double y_value) const { return plot.y + (y.hi - y_value) / y.span() * plot.h; }
};

//! Sizes of a drawing: CSS pixels, and the resolution of a PNG (96 dpi = one pixel per px).
struct Page {
  double width_px = 800, height_px = 600;
  double dpi = 96;
};

//! The layout of a figure on a page (axes ranges, ticks, plot areas).
std::vector<PanelLayout> layout(const Figure& figure, const Page& page);

//! Output formats.
enum class Format { svg, png, pdf };

//! The figure drawn as the bytes of an SVG, PNG or PDF file. SVG is deterministic: the same
//! figure and page give the same bytes (text is drawn from the built-in stroke font).
std::string render(const Figure& figure, const Page& page, Format format);

} // namespace rig::plot
