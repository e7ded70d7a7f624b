// A panel's legend laid out (render.hpp): labels cut to a share of the plot's width, columns
// when one is too tall, "+N more" when even the columns cannot hold them all.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "style.hpp"
#include "rig/plot/font.hpp"
#include "rig/plot/render.hpp"

namespace rig::plot {

namespace {

double label_width(std::string_view text) { return text_width_em(text) * style::tick_font; }

// the number of points of the panel's series inside a box (a sample of long series)
std::size_t points_in(const Panel& panel, const PanelLayout& p, const Rect& box) {
  std::size_t hidden = 0;
  for (const auto& s : panel.series) {
    if (!s.x || !s.y) continue;
    const std::size_t n = std::min(s.x->size(), s.y->size()), stride = std::max<std::size_t>(1, n / 4000);
    for (std::size_t i = 0; i < n; i += stride) {
      const double px = p.px((*s.x)[i]), py = p.py((*s.y)[i]);
      hidden += px >= box.x && px <= box.x + box.w && py >= box.y && py <= box.y + box.h;
    }
  }
  return hidden;
}

} // namespace

LegendLayout legend_layout(const Panel& panel, const PanelLayout& p) {
  LegendLayout out;
  const std::size_t n = panel.series.size();
  if (!panel.legend || n < 2) return out;
  using namespace style;
  const double room_w = p.plot.w - 2 * legend_margin, room_h = p.plot.h - 2 * legend_margin;
  const double decoration = 2 * legend_inner + legend_sample + legend_gap; // a column without its label
  // a label gets at most a third of the plot's width (and never less than 40 px)
  double widest = 0;
  for (const auto& s : panel.series) widest = std::max(widest, label_width(s.label));
  const double max_label = std::min(widest, std::max(40.0, std::min(room_w / 3, room_w - decoration)));
  const double column_w = decoration + max_label;
  // rows that fit the height; columns that fit two thirds of the width
  const auto rows_fit = static_cast<std::size_t>(std::max(0.0, std::floor((room_h - 2 * legend_inner + 5) / legend_row)));
  const auto columns_fit = static_cast<std::size_t>(std::max(1.0, std::floor(room_w * 2 / 3 / column_w)));
  const std::size_t capacity = rows_fit * columns_fit;
  if (capacity < 2 || column_w > room_w) return out; // no room for a legend at all
  std::size_t shown = n, columns = (n + rows_fit - 1) / rows_fit;
  if (n > capacity) shown = capacity - 1, out.more = n - shown, columns = columns_fit;
  const std::size_t places = shown + (out.more > 0);
  out.rows = static_cast<int>((places + columns - 1) / columns);
  // the labels, cut to fit; a column is as wide as its widest label needs
  double used = 0;
  for (std::size_t i = 0; i < shown; ++i) {
    out.series.push_back(i);
    out.labels.push_back(fit_text_em(panel.series[i].label, max_label / tick_font));
    used = std::max(used, label_width(out.labels.back()));
  }
  if (out.more > 0) used = std::max(used, label_width(fmt::format("+{} more", out.more)) - legend_sample - legend_gap);
  out.column_w = decoration + used;
  const double w = out.column_w * static_cast<double>(columns);
  const double h = 2 * legend_inner + legend_row * out.rows - 5;
  // the corner where the box hides the fewest points (top right first, on a tie)
  std::size_t fewest = SIZE_MAX;
  for (int corner = 0; corner < 4; ++corner) {
    const Rect box{corner % 2 == 0 ? p.plot.x + p.plot.w - w - legend_margin : p.plot.x + legend_margin,
                   corner < 2 ? p.plot.y + legend_margin : p.plot.y + p.plot.h - h - legend_margin, w, h};
    const std::size_t hidden = points_in(panel, p, box);
    if (hidden < fewest) fewest = hidden, out.box = box;
  }
  return out;
}

} // namespace rig::plot
