// Stroke-font text on cairo (text.hpp).
#include "text.hpp"

#include "rig/plot/font.hpp"

namespace rig::plot {

double text_width(std::string_view text, double size) { return text_width_em(text) * size; }

void draw_text(cairo_t* cr, std::string_view text, double x, double y, double size, HAlign h, VAlign v, Color color,
               double angle) {
  const double w = text_width(text, size);
  const double dx = h == HAlign::left ? 0 : h == HAlign::center ? -w / 2 : -w;
  const double dy = v == VAlign::baseline ? 0 : v == VAlign::middle ? cap_height_em * size / 2 : cap_height_em * size;
  cairo_save(cr);
  cairo_translate(cr, x, y);
  if (angle != 0) cairo_rotate(cr, angle);
  cairo_new_path(cr);
  for (const auto& stroke : text_strokes(text)) {
    for (std::size_t i = 0; i < stroke.size(); ++i) {
      const double px = dx + stroke[i].x * size, py = dy - stroke[i].y * size;
      if (i == 0) cairo_move_to(cr, px, py);
      else cairo_line_to(cr, px, py);
    }
    // a one-point stroke (none in the font today) still shows as a dot
    if (stroke.size() == 1) cairo_rel_line_to(cr, 0, 0);
  }
  cairo_restore(cr);
  cairo_set_source_rgb(cr, color.r, color.g, color.b);
  cairo_set_line_width(cr, size * 0.085);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_stroke(cr);
}

} // namespace rig::plot
