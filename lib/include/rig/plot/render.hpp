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

//! A panel's legend: its box in a corner of the plot area, the series it lists (column by
//! column, top to bottom) with their labels cut to fit, and how many it leaves out, told as
//! "+N more" in its last place.
struct LegendLayout {
  Rect box; //!< w == 0: no legend
  std::vector<std::size_t> series;
  std::vector<std::string> labels;
  int rows = 0;
  double column_w = 0;
  std::size_t more = 0;
};

//! Where one panel goes: its plot area, the ranges and ticks of its axes, its y label (cut to
//! the panel's height) and its legend.
struct PanelLayout {
  Rect plot;
  Range x, y;
  Ticks x_ticks, y_ticks;
  std::string y_label;
  LegendLayout legend;
  //! The pixel position of a data point (y down).
  [[nodiscard]] double px(double x_value) const { return plot.x + (x_value - x.lo) / x.span() * plot.w; }
  [[nodiscard]] double py(double y_value) const { return plot.y + (y.hi - y_value) / y.span() * plot.h; }
};

//! Sizes of a drawing: CSS pixels, and the resolution of a PNG (96 dpi = one pixel per px).
struct Page {
  double width_px = 800, height_px = 600;
  double dpi = 96;
};

//! An event's label above the top panel: the event, its text (cut to fit), left edge and baseline.
struct EventLabelLayout {
  std::size_t event = 0;
  std::string text;
  double x = 0, baseline = 0;
};

//! Where everything of a figure goes on a page; every text is cut to stay inside its place.
struct FigureLayout {
  std::vector<PanelLayout> panels;
  std::vector<EventLabelLayout> event_labels; //!< the labels that found room, none overlapping
  std::string title, x_label;
};

//! The layout of a figure on a page (axes ranges, ticks, plot areas, legends, labels).
FigureLayout layout(const Figure& figure, const Page& page);

//! The legend of a panel laid out in its plot area: one column when it fits, else several, else
//! as many series as fit and "+N more"; in the corner where it hides the fewest points.
LegendLayout legend_layout(const Panel& panel, const PanelLayout& p);

//! Output formats.
enum class Format { svg, png, pdf };

//! The figure drawn as the bytes of an SVG, PNG or PDF file. SVG is deterministic: the same
//! figure and page give the same bytes (text is drawn from the built-in stroke font).
std::string render(const Figure& figure, const Page& page, Format format);

} // namespace rig::plot
