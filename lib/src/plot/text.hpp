#pragma once
// Text on a cairo context from the built-in stroke font (font.hpp).
#include <string_view>

#include <cairo.h>

#include "rig/plot/figure.hpp"

namespace rig::plot {

enum class HAlign { left, center, right };
enum class VAlign { baseline, middle, top };

//! Strokes text at (x, y) in the colour, `size` px high (the em), turned by `angle` radians.
void draw_text(cairo_t* cr, std::string_view text, double x, double y, double size, HAlign h, VAlign v, Color color,
               double angle = 0);

//! The width of text in px at `size`.
double text_width(std::string_view text, double size);

} // namespace rig::plot
