// The stroke font covers printable ASCII and the unit signs, inside its em box.
#include <doctest/doctest.h>

#include <string>

#include "rig/plot/font.hpp"

using namespace rig::plot;

TEST_CASE("every printable ASCII character has its own glyph, not the missing box") {
  const auto box = text_strokes("\x01");
  for (char c = '!'; c <= '~'; ++c) {
    const std::string s(1, c);
    INFO("character '" << s << "'");
    const auto strokes = text_strokes(s);
    REQUIRE(!strokes.empty());
    CHECK(text_width_em(s) > 0);
    CHECK(strokes != box);
    // inside the em: from the descender to just above the capitals, within the advance
    for (const auto& st : strokes) {
      for (const auto& p : st) {
        CHECK(p.y >= -0.3 * cap_height_em - 1e-12);
        CHECK(p.y <= 1.1 * cap_height_em + 1e-12);
        CHECK(p.x >= 0);
        CHECK(p.x <= text_width_em(s) + 0.15 * cap_height_em);
      }
    }
  }
}

TEST_CASE("text advances glyph by glyph; unit signs are in the font") {
  CHECK(text_width_em("ab") > text_width_em("a"));
  CHECK(text_width_em("") == 0);
  CHECK(text_strokes(" ").empty());
  for (const char* s : {"°", "²", "·", "µ"}) {
    INFO(s);
    CHECK(text_strokes(s) != text_strokes("\x01"));
  }
}
