#pragma once
// Sizes and colours shared by the layout and the renderer, in CSS pixels.
#include "rig/plot/figure.hpp"

namespace rig::plot::style {

inline constexpr double pad = 12;           // around the page
inline constexpr double tick_font = 12;     // tick labels, legend
inline constexpr double label_font = 13;    // axis labels
inline constexpr double title_font = 16;    // the figure's title
inline constexpr double marker_font = 11;   // event and hline labels
inline constexpr double tick_length = 5;
inline constexpr double panel_gap = 14;
inline constexpr double event_band = 16;    // a row of event labels above the top panel
inline constexpr int event_rows = 3;        // at most, stacked
inline constexpr double legend_row = 17;    // legend: row pitch, line sample, gaps
inline constexpr double legend_sample = 22;
inline constexpr double legend_gap = 6;
inline constexpr double legend_inner = 6;
inline constexpr double legend_margin = 8;  // from the plot frame
inline constexpr double right_margin = 28;
inline constexpr double line_width = 1.5;   // series
inline constexpr double marker_radius = 3;  // a series of one point
inline constexpr double data_pad = 0.05;    // of the span, on y (and x for paths)

inline constexpr Color background{1, 1, 1};
inline constexpr Color ink{0.1, 0.1, 0.1};
inline constexpr Color frame{0.2, 0.2, 0.2};
inline constexpr Color grid{0.88, 0.88, 0.88};
inline constexpr Color marker{0.45, 0.45, 0.45};
inline constexpr Color limit{0.75, 0.1, 0.1};

} // namespace rig::plot::style
