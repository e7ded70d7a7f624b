// The series palette (figure.hpp): ten colours that stay apart on white and in print, and the
// dashes that tell series apart past ten.
#include "rig/plot/figure.hpp"

#include <array>

namespace rig::plot {

Color palette(std::size_t k) {
  static constexpr std::array<Color, 10> colors{{
      {0.122, 0.467, 0.706}, // blue
      {1.000, 0.498, 0.055}, // orange
      {0.173, 0.627, 0.173}, // green
      {0.839, 0.153, 0.157}, // red
      {0.580, 0.404, 0.741}, // purple
      {0.549, 0.337, 0.294}, // brown
      {0.890, 0.467, 0.761}, // pink
      {0.498, 0.498, 0.498}, // grey
      {0.737, 0.741, 0.133}, // olive
      {0.090, 0.745, 0.812}, // cyan
  }};
  return colors[k % colors.size()];
}

Dash dash_of(std::size_t k, bool reference) {
  if (reference) return Dash::dashed;
  static constexpr std::array<Dash, 3> cycle{Dash::solid, Dash::dotted, Dash::dash_dot};
  return cycle[(k / 10) % cycle.size()];
}

} // namespace rig::plot
