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

TEST_CASE("fit_text_em keeps text that fits and cuts the rest after a whole character, with an ellipsis") {
  const std::string text = "theta_ref, omega_ref [rad/s]; torque [N\u00b7m]";
  CHECK(fit_text_em(text, text_width_em(text)) == text);
  CHECK(fit_text_em("", 0) == "");
  CHECK(fit_text_em(text, 0.1) == ""); // not even the ellipsis fits
  for (double max = 0.5; max < text_width_em(text); max += 0.37) {
    const std::string cut = fit_text_em(text, max);
    INFO("max " << max << " cut '" << cut << "'");
    CHECK(text_width_em(cut) <= max + 1e-12);
    REQUIRE(cut.size() >= 3);
    CHECK(cut.ends_with("\u2026"));
    const std::string head = cut.substr(0, cut.size() - 3);
    CHECK(text.starts_with(head));
    CHECK(!head.ends_with(" "));
    // a cut never splits the two bytes of the middle dot
    CHECK((head.empty() || static_cast<unsigned char>(head.back()) != 0xc2));
  }
  CHECK(text_strokes("\u2026") != text_strokes("\x01")); // the ellipsis is a glyph of its own
}
