#pragma once
// The unit of a column, from its name (doc/design.md, Data contracts: SI units; a quantity in other
// units says so in its name, `angle_deg`).
#include <string>
#include <string_view>
#include <vector>

namespace rig::plot {

//! The unit of a column by name ("m", "rad/s", "N·m", ...), or "" when the name does not say.
std::string unit_of(std::string_view column);

//! An axis label for columns: names grouped by unit, e.g. "x, y [m]" or "x [m]; theta [rad]".
std::string axis_label(const std::vector<std::string>& columns);

} // namespace rig::plot
