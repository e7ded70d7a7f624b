#pragma once
// A quick look in the terminal: the figure's series drawn with Unicode braille dots.
#include <string>

#include "rig/plot/figure.hpp"

namespace rig::plot {

//! Sizes of a preview in character cells, and whether to colour series with ANSI escapes.
struct TextPage {
  int columns = 80;
  int rows = 24;
  bool color = false;
};

//! The figure as lines of text: each panel a grid of braille characters (2 x 4 dots each)
//! with its y range on the left, the shared x range under the bottom panel and a legend.
std::string preview(const Figure& figure, const TextPage& page);

//! The size of the terminal on stdout (or 80 x 24).
TextPage terminal_page();

} // namespace rig::plot
