// The built-in stroke font (font.hpp): one line of polylines per glyph, drawn for rig on a grid
// where capitals are 10 units high, the x-height is 7 and descenders reach -3.
#include "rig/plot/font.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace rig::plot {

namespace {

constexpr double unit_em = cap_height_em / 10.0;

// a glyph: its code point, advance width and strokes "x,y x,y ...", strokes split by '/'
struct GlyphSource {
  char32_t code;
  int advance;
  const char* strokes;
};

constexpr GlyphSource glyph_sources[] = {
    {U' ', 5, ""},
    {U'!', 3, "1,10 1,3/0,0 1,0 1,1 0,1 0,0"},
    {U'"', 5, "1,10 1,7/3,10 3,7"},
    {U'#', 9, "2,0 3,10/5,0 6,10/0,3 7,3/1,7 8,7"},
    {U'$', 8, "6,8 5,9 1,9 0,8 0,6 1,5 5,5 6,4 6,2 5,1 1,1 0,2/3,10 3,0"},
    {U'%', 9, "0,0 7,10/1,10 0,9 1,8 2,9 1,10/6,2 5,1 6,0 7,1 6,2"},
    {U'&', 9, "7,0 1,7 1,9 2,10 4,10 5,9 5,7 0,3 0,1 1,0 4,0 7,3"},
    {U'\'', 3, "1,10 1,7"},
    {U'(', 5, "3,11 1,8 1,2 3,-1"},
    {U')', 5, "0,11 2,8 2,2 0,-1"},
    {U'*', 8, "3,9 3,3/0,8 6,4/0,4 6,8"},
    {U'+', 8, "3,8 3,2/0,5 6,5"},
    {U',', 3, "0,0 1,0 1,1 0,1 0,0/1,0 0,-2"},
    {U'-', 7, "0,5 5,5"},
    {U'.', 3, "0,0 1,0 1,1 0,1 0,0"},
    {U'/', 7, "0,-1 6,11"},
    {U'0', 8, "1,0 5,0 6,1 6,9 5,10 1,10 0,9 0,1 1,0"},
    {U'1', 8, "1,8 3,10 3,0/1,0 5,0"},
    {U'2', 8, "0,9 1,10 5,10 6,9 6,6 0,0 6,0"},
    {U'3', 8, "0,9 1,10 5,10 6,9 6,6 5,5 2,5/5,5 6,4 6,1 5,0 1,0 0,1"},
    {U'4', 8, "5,0 5,10 0,3 6,3"},
    {U'5', 8, "6,10 0,10 0,5 5,5 6,4 6,1 5,0 1,0 0,1"},
    {U'6', 8, "5,10 2,10 0,8 0,1 1,0 5,0 6,1 6,4 5,5 0,5"},
    {U'7', 8, "0,10 6,10 2,0"},
    {U'8', 8, "1,5 0,6 0,9 1,10 5,10 6,9 6,6 5,5 1,5 0,4 0,1 1,0 5,0 6,1 6,4 5,5"},
    {U'9', 8, "6,5 1,5 0,6 0,9 1,10 5,10 6,9 6,2 4,0 1,0"},
    {U':', 3, "0,6 1,6 1,7 0,7 0,6/0,0 1,0 1,1 0,1 0,0"},
    {U';', 3, "0,6 1,6 1,7 0,7 0,6/0,0 1,0 1,1 0,1 0,0/1,0 0,-2"},
    {U'<', 8, "6,8 0,5 6,2"},
    {U'=', 8, "0,7 6,7/0,3 6,3"},
    {U'>', 8, "0,8 6,5 0,2"},
    {U'?', 8, "0,9 1,10 5,10 6,9 6,7 3,5 3,3/3,0 4,0 4,1 3,1 3,0"},
    {U'@', 9, "5,3 5,7 3,7 2,6 2,4 3,3 5,3 6,4 7,6 7,8 5,10 2,10 0,8 0,2 2,0 6,0"},
    {U'A', 8, "0,0 3,10 6,0/1,3 5,3"},
    {U'B', 8, "0,0 0,10 5,10 6,9 6,6 5,5 0,5/5,5 6,4 6,1 5,0 0,0"},
    {U'C', 8, "6,9 5,10 1,10 0,9 0,1 1,0 5,0 6,1"},
    {U'D', 8, "0,0 0,10 4,10 6,8 6,2 4,0 0,0"},
    {U'E', 8, "6,10 0,10 0,0 6,0/0,5 4,5"},
    {U'F', 8, "6,10 0,10 0,0/0,5 4,5"},
    {U'G', 8, "6,9 5,10 1,10 0,9 0,1 1,0 5,0 6,1 6,4 3,4"},
    {U'H', 8, "0,0 0,10/6,0 6,10/0,5 6,5"},
    {U'I', 6, "0,10 4,10/2,10 2,0/0,0 4,0"},
    {U'J', 8, "6,10 6,1 5,0 1,0 0,1 0,3"},
    {U'K', 8, "0,0 0,10/6,10 0,4/2,6 6,0"},
    {U'L', 8, "0,10 0,0 6,0"},
    {U'M', 10, "0,0 0,10 4,4 8,10 8,0"},
    {U'N', 8, "0,0 0,10 6,0 6,10"},
    {U'O', 8, "2,0 4,0 6,2 6,8 4,10 2,10 0,8 0,2 2,0"},
    {U'P', 8, "0,0 0,10 5,10 6,9 6,6 5,5 0,5"},
    {U'Q', 8, "2,0 4,0 6,2 6,8 4,10 2,10 0,8 0,2 2,0/4,2 7,-1"},
    {U'R', 8, "0,0 0,10 5,10 6,9 6,6 5,5 0,5/3,5 6,0"},
    {U'S', 8, "6,9 5,10 1,10 0,9 0,6 1,5 5,5 6,4 6,1 5,0 1,0 0,1"},
    {U'T', 8, "0,10 6,10/3,10 3,0"},
    {U'U', 8, "0,10 0,1 1,0 5,0 6,1 6,10"},
    {U'V', 8, "0,10 3,0 6,10"},
    {U'W', 10, "0,10 2,0 4,7 6,0 8,10"},
    {U'X', 8, "0,0 6,10/0,10 6,0"},
    {U'Y', 8, "0,10 3,5 6,10/3,5 3,0"},
    {U'Z', 8, "0,10 6,10 0,0 6,0"},
    {U'[', 5, "3,11 1,11 1,-1 3,-1"},
    {U'\\', 7, "0,11 6,-1"},
    {U']', 5, "0,11 2,11 2,-1 0,-1"},
    {U'^', 8, "0,7 3,10 6,7"},
    {U'_', 8, "0,-2 6,-2"},
    {U'`', 4, "1,10 2,8"},
    {U'a', 8, "1,7 5,7 6,6 6,0/6,4 1,4 0,3 0,1 1,0 4,0 6,2"},
    {U'b', 8, "0,10 0,0/0,5 2,7 5,7 6,6 6,1 5,0 2,0 0,2"},
    {U'c', 8, "6,6 5,7 1,7 0,6 0,1 1,0 5,0 6,1"},
    {U'd', 8, "6,10 6,0/6,5 4,7 1,7 0,6 0,1 1,0 4,0 6,2"},
    {U'e', 8, "0,4 6,4 6,6 5,7 1,7 0,6 0,1 1,0 5,0 6,1"},
    {U'f', 6, "5,10 3,10 2,9 2,0/0,7 4,7"},
    {U'g', 8, "6,7 6,-2 5,-3 1,-3 0,-2/6,5 4,7 1,7 0,6 0,2 1,1 4,1 6,3"},
    {U'h', 8, "0,10 0,0/0,5 2,7 5,7 6,6 6,0"},
    {U'i', 3, "1,7 1,0/1,9 1,10"},
    {U'j', 5, "3,7 3,-2 2,-3 0,-3/3,10 3,9"},
    {U'k', 7, "0,10 0,0/5,7 0,2/2,4 5,0"},
    {U'l', 4, "1,10 1,1 2,0"},
    {U'm', 10, "0,7 0,0/0,6 1,7 3,7 4,6 4,0/4,6 5,7 7,7 8,6 8,0"},
    {U'n', 8, "0,7 0,0/0,5 2,7 5,7 6,6 6,0"},
    {U'o', 8, "1,0 5,0 6,1 6,6 5,7 1,7 0,6 0,1 1,0"},
    {U'p', 8, "0,7 0,-3/0,5 2,7 5,7 6,6 6,1 5,0 2,0 0,2"},
    {U'q', 8, "6,7 6,-3/6,5 4,7 1,7 0,6 0,1 1,0 4,0 6,2"},
    {U'r', 7, "0,7 0,0/0,4 3,7 6,7"},
    {U's', 8, "6,6 5,7 1,7 0,6 0,5 1,4 5,3 6,2 6,1 5,0 1,0 0,1"},
    {U't', 7, "2,10 2,1 3,0 5,0/0,7 5,7"},
    {U'u', 8, "0,7 0,1 1,0 4,0 6,2/6,7 6,0"},
    {U'v', 8, "0,7 3,0 6,7"},
    {U'w', 10, "0,7 2,0 4,5 6,0 8,7"},
    {U'x', 8, "0,0 6,7/0,7 6,0"},
    {U'y', 8, "0,7 3,0/6,7 2,-3 0,-3"},
    {U'z', 8, "0,7 6,7 0,0 6,0"},
    {U'{', 5, "3,11 2,10 2,6 1,5 2,4 2,0 3,-1"},
    {U'|', 3, "1,11 1,-1"},
    {U'}', 5, "0,11 1,10 1,6 2,5 1,4 1,0 0,-1"},
    {U'~', 8, "0,5 1,6 2,6 4,5 5,5 6,6"},
    {U'\u00b0', 5, "1,10 0,9 1,8 2,9 1,10"},       // degree sign
    {U'\u00b2', 5, "0,9 1,10 2,10 3,9 0,6 3,6"},   // superscript two
    {U'\u00b5', 8, "0,-3 0,7/0,1 1,0 4,0 6,2/6,7 6,0"}, // micro sign
    {U'\u00b7', 3, "0,4 1,4 1,5 0,5 0,4"},                     // middle dot
    {U'\u2212', 7, "0,5 5,5"},                     // minus sign
    {U'\u2026', 9, "0,0 1,0 1,1 0,1 0,0/3,0 4,0 4,1 3,1 3,0/6,0 7,0 7,1 6,1 6,0"}, // ellipsis
};

// the box drawn for characters the font lacks
constexpr GlyphSource missing_glyph{0, 8, "0,0 6,0 6,10 0,10 0,0"};

const GlyphSource& glyph(char32_t c) {
  for (const auto& g : glyph_sources)
    if (g.code == c) return g;
  return missing_glyph;
}

// decode one UTF-8 sequence; malformed bytes read as U+FFFD
char32_t next_code(std::string_view s, std::size_t& i) {
  const auto b0 = static_cast<unsigned char>(s[i++]);
  if (b0 < 0x80) return b0;
  int extra = b0 >= 0xf0 ? 3 : b0 >= 0xe0 ? 2 : b0 >= 0xc0 ? 1 : -1;
  if (extra < 0) return 0xfffd;
  char32_t c = b0 & (0x3f >> extra);
  for (; extra > 0; --extra) {
    if (i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xc0) != 0x80) return 0xfffd;
    c = (c << 6) | (static_cast<unsigned char>(s[i++]) & 0x3f);
  }
  return c;
}

// parse "x,y x,y/x,y ..." into strokes offset by x0 (grid units)
void append_strokes(const char* text, double x0, std::vector<Stroke>& out) {
  Stroke current;
  const std::string_view s(text);
  std::size_t i = 0;
  auto read_int = [&](int& v) {
    bool neg = false;
    if (s[i] == '-') {
      neg = true;
      ++i;
    }
    v = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') v = v * 10 + (s[i++] - '0');
    if (neg) v = -v;
  };
  while (i < s.size()) {
    if (s[i] == ' ') {
      ++i;
      continue;
    }
    if (s[i] == '/') {
      if (!current.empty()) out.push_back(std::move(current));
      current.clear();
      ++i;
      continue;
    }
    int x = 0, y = 0;
    read_int(x);
    ++i; // ','
    read_int(y);
    current.push_back({(x0 + x) * unit_em, y * unit_em});
  }
  if (!current.empty()) out.push_back(std::move(current));
}

} // namespace

double text_width_em(std::string_view utf8) {
  int units = 0;
  for (std::size_t i = 0; i < utf8.size();) units += glyph(next_code(utf8, i)).advance;
  // the last glyph's spacing is not part of the text
  return units > 0 ? (units - 2) * unit_em : 0.0;
}

std::vector<Stroke> text_strokes(std::string_view utf8) {
  std::vector<Stroke> out;
  int x = 0;
  for (std::size_t i = 0; i < utf8.size();) {
    const GlyphSource& g = glyph(next_code(utf8, i));
    append_strokes(g.strokes, x, out);
    x += g.advance;
  }
  return out;
}

std::string fit_text_em(std::string_view utf8, double max_em) {
  max_em += 1e-9; // a width that was px / size a moment ago still fits
  if (text_width_em(utf8) <= max_em) return std::string(utf8);
  const std::string_view ellipsis = "\u2026";
  const double room = max_em - text_width_em(ellipsis);
  if (room < 0) return "";
  // the longest run of whole characters from the start that leaves room for the ellipsis
  std::size_t cut = 0;
  int units = 0;
  for (std::size_t i = 0; i < utf8.size();) {
    units += glyph(next_code(utf8, i)).advance;
    if (units * unit_em > room) break;
    cut = i;
  }
  while (cut > 0 && utf8[cut - 1] == ' ') --cut; // no space before the ellipsis
  return std::string(utf8.substr(0, cut)) + std::string(ellipsis);
}

} // namespace rig::plot
