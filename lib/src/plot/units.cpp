// Units from column names (units.hpp): the standard names of doc/design.md, unit suffixes such as
// `_deg` or `_Nm`, and the quantity words force, torque, voltage and current.
#include "rig/plot/units.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace rig::plot {

namespace {

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}
bool starts_with(std::string_view s, std::string_view head) { return s.substr(0, head.size()) == head; }

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// suffixes that state a unit (`period_s`, `max_torque_Nm`, `angle_deg`), case-sensitive
constexpr std::array<std::pair<std::string_view, std::string_view>, 16> unit_suffixes{{
    {"_deg", "deg"}, {"_rad", "rad"}, {"_mm", "mm"}, {"_m", "m"},   {"_ms", "ms"},   {"_us", "µs"},
    {"_s", "s"},     {"_Nm", "N·m"},  {"_N", "N"},   {"_V", "V"},   {"_mV", "mV"},   {"_A", "A"},
    {"_mA", "mA"},   {"_Hz", "Hz"},   {"_W", "W"},   {"_rpm", "rpm"},
}};

// suffixes that qualify a quantity without changing its unit (`x_ref`, `theta_err`)
constexpr std::array<std::string_view, 6> qualifiers{"_ref", "_err", "_error", "_cmd", "_est", "_meas"};

// the standard column names of doc/design.md
constexpr std::array<std::pair<std::string_view, std::string_view>, 15> standard{{
    {"t", "s"},       {"x", "m"},       {"y", "m"},      {"z", "m"},       {"s", "m"},
    {"theta", "rad"}, {"vx", "m/s"},    {"vy", "m/s"},   {"v", "m/s"},     {"vn", "m/s"},
    {"omega", "rad/s"}, {"ax", "m/s²"}, {"ay", "m/s²"},  {"alpha", "rad/s²"}, {"speed", "m/s"},
}};

} // namespace

std::string unit_of(std::string_view column) {
  for (const auto& [suffix, unit] : unit_suffixes)
    if (ends_with(column, suffix) && column.size() > suffix.size()) return std::string(unit);
  // strip qualifiers: x_ref is in the unit of x
  std::string_view base = column;
  for (bool stripped = true; stripped;) {
    stripped = false;
    for (auto q : qualifiers) {
      if (ends_with(base, q) && base.size() > q.size()) {
        base.remove_suffix(q.size());
        stripped = true;
      }
    }
  }
  // an error named by the prefix e_ (e_x, e_theta) is in the unit of its quantity
  if (base.size() > 2 && base.substr(0, 2) == "e_") base.remove_prefix(2);
  for (const auto& [name, unit] : standard)
    if (base == name) return std::string(unit);
  // per-leg columns: leg<l>_steer, leg<l>_wheel, leg<l>_theta1, leg<l>_theta2
  if (starts_with(base, "leg")) {
    if (ends_with(base, "_wheel")) return "m/s";
    if (ends_with(base, "_steer") || ends_with(base, "_theta1") || ends_with(base, "_theta2")) return "rad";
  }
  // angles and rates named by their symbol (theta1, omega_wheel)
  if (starts_with(base, "theta") || starts_with(base, "phi") || starts_with(base, "psi")) return "rad";
  if (starts_with(base, "omega")) return "rad/s";
  // quantity words; F alone or with a subscript (F, Fx, F1, F_left) is a force
  const std::string l = lower(base);
  auto letter = [&](std::size_t i) { return i < base.size() && std::isalpha(static_cast<unsigned char>(base[i])); };
  const bool f_subscript = base[0] == 'F' && (base.size() == 1 || !std::islower(static_cast<unsigned char>(base[1])) ||
                                              (std::string_view("xyz").find(base[1]) != std::string_view::npos && !letter(2)));
  if (f_subscript || l.find("force") != std::string::npos) return "N";
  if (starts_with(l, "tau") || l.find("torque") != std::string::npos) return "N·m";
  if (l.find("voltage") != std::string::npos) return "V";
  if (l.find("current") != std::string::npos) return "A";
  return "";
}

std::string axis_label(const std::vector<std::string>& columns) {
  // group names by unit, in order of first appearance
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (const auto& c : columns) {
    const std::string u = unit_of(c);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == u; });
    if (it == groups.end()) {
      groups.push_back({u, {}});
      it = groups.end() - 1;
    }
    if (std::find(it->second.begin(), it->second.end(), c) == it->second.end()) it->second.push_back(c);
  }
  std::string out;
  for (const auto& [unit, names] : groups) {
    if (!out.empty()) out += "; ";
    for (std::size_t i = 0; i < names.size(); ++i) out += (i > 0 ? ", " : "") + names[i];
    if (!unit.empty()) out += " [" + unit + "]";
  }
  return out;
}

} // namespace rig::plot
