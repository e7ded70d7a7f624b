#include "rig/sim/envelope.hpp"

#include <cmath>

#include <fmt/format.h>

namespace rig::sim {

std::string envelope_breach(const AirsatModel& m, const AirsatState& s, std::optional<double> position_error_m) {
  // each quantity against its limit, in the order a consumer would look for the cause
  const struct {
    const char* what;
    double value, limit;
    const char* unit;
  } checks[] = {
      {"position error", position_error_m.value_or(0.0), m.envelope_position_error_m, "m"},
      {"speed", std::hypot(s.vx, s.vy), m.envelope_speed_m_s, "m/s"},
      {"rotation rate", std::abs(s.omega), m.envelope_omega_rad_s, "rad/s"},
      {"wheel speed", std::abs(s.wheel_rad_s), m.envelope_wheel_speed_rad_s, "rad/s"},
  };
  for (const auto& c : checks)
    if (c.value > c.limit) return fmt::format("{} {:.4g} {} exceeds the envelope's {} {}", c.what, c.value, c.unit, c.limit, c.unit);
  return {};
}

} // namespace rig::sim
