#pragma once
// The built-in stroke font: text as polylines, so plots look the same on every machine.
//
// Why a stroke font and not FreeType + a font file: golden-file tests compare SVG bytes, and
// text drawn from a system font depends on which fonts fontconfig finds, on FreeType's version
// and on hinting. Glyphs that are a few polylines of our own go through the same cairo path code
// as the data lines, so the output depends only on the input, the flags and cairo itself.
#include <string>
#include <string_view>
#include <vector>

namespace rig::plot {

//! A point of a glyph stroke in em units: x to the right, y up from the baseline.
struct StrokePoint {
  double x = 0, y = 0;
  bool operator==(const StrokePoint&) const = default;
};
using Stroke = std::vector<StrokePoint>;

//! Height of capital letters as a fraction of the em (the font size).
inline constexpr double cap_height_em = 0.7;

//! Advance width of UTF-8 text in em units (multiply by the font size for pixels).
double text_width_em(std::string_view utf8);

//! The strokes of UTF-8 text set from x = 0 on the baseline, in em units. Characters the font
//! does not have are drawn as an empty box.
std::vector<Stroke> text_strokes(std::string_view utf8);

//! The text as it fits in `max_em`: whole, or cut after a whole character and ended with an
//! ellipsis ("…"); empty when not even the ellipsis fits.
std::string fit_text_em(std::string_view utf8, double max_em);

} // namespace rig::plot
