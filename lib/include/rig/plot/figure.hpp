#pragma once
// The figure model: what a plot shows (panels of series, axes, markers), apart from how it is
// drawn. The renderer (render.hpp) lays it out and draws it with cairo; preview.hpp draws it in
// a terminal.
#include <memory>
#include <string>
#include <vector>

namespace rig::plot {

//! An sRGB colour, components in [0, 1].
struct Color {
  double r = 0, g = 0, b = 0;
};

//! The colour of the k-th series of a panel (a fixed palette of ten, repeating).
Color palette(std::size_t k);

//! How a line is stroked.
enum class Dash { solid, dashed, dotted, dash_dot };

//! The dash of the k-th series of a panel: a reference is dashed; the others are solid for the
//! first ten colours, dotted for the next ten, dash-dotted for the ten after, so no two of 30
//! look alike.
Dash dash_of(std::size_t k, bool reference);

//! Values of a column, shared by the series that draw it.
using Values = std::shared_ptr<const std::vector<double>>;

//! One line: y against x, point by point.
struct Series {
  std::string label; //!< in the legend
  Values x, y;
  Color color;
  Dash dash = Dash::solid; //!< dashed for a reference
};

//! A horizontal line across a panel (a limit such as 12 V).
struct HLine {
  double y = 0;
  std::string label;
};

//! A vertical marker at an x value (a change of state), drawn across every panel.
struct Event {
  double x = 0;
  std::string label;
};

//! One set of axes.
struct Panel {
  std::string y_label;
  std::vector<Series> series;
  std::vector<HLine> hlines;
  bool equal_scale = false; //!< one data unit is as long on x as on y (paths)
  bool grid = true;
  bool legend = true; //!< drawn when the panel has two series or more
};

//! Panels stacked top to bottom, sharing one x axis.
struct Figure {
  std::string title;
  std::string x_label;
  std::vector<Panel> panels;
  std::vector<Event> events;
};

} // namespace rig::plot
