#include "rig/kin/model.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "rig/io/data.hpp"

namespace rig::kin {

namespace {

// a number at /section/key, and the checks every model value gets
struct Reader {
  const io::Document& doc;

  double get(const io::Json& section, std::string_view section_path, std::string_view key) const {
    const io::Json& value = io::member(doc, section, key, section_path);
    return io::number(doc, value, fmt::format("{}/{}", section_path, key));
  }
  double positive(const io::Json& section, std::string_view section_path, std::string_view key) const {
    const double v = get(section, section_path, key);
    if (!(v > 0)) fail_data(fmt::format("{}/{} is {}: expected a positive number", section_path, key, v), Where{doc.name});
    return v;
  }
  void ordered(std::string_view what, double lo, double hi) const {
    if (!(lo < hi)) fail_data(fmt::format("{}: minimum {} is not below maximum {}", what, lo, hi), Where{doc.name});
  }
};

} // namespace

Model parse_model(const io::Document& doc) {
  io::require_schema(doc, "rig.model/1");
  const Reader r{doc};
  Model m;

  // hip axes, in the leg order of Table 6
  const io::Json& legs = io::member(doc, doc.json, "legs", "");
  if (!legs.is_array() || legs.size() != leg_count)
    fail_data(fmt::format("/legs: expected an array of {} legs {{\"x_m\", \"y_m\"}}", leg_count), Where{doc.name});
  for (int l = 0; l < leg_count; ++l) {
    const std::string path = fmt::format("/legs/{}", l);
    const io::Json& leg = legs[static_cast<std::size_t>(l)];
    m.p_leg_body[static_cast<std::size_t>(l)] = {r.get(leg, path, "x_m"), r.get(leg, path, "y_m")};
  }
  for (int i = 0; i < leg_count; ++i)
    for (int j = i + 1; j < leg_count; ++j)
      if ((m.p_leg_body[static_cast<std::size_t>(i)] - m.p_leg_body[static_cast<std::size_t>(j)]).norm() < 1e-6)
        fail_data(fmt::format("/legs: legs {} and {} are at the same place: expected distinct hip positions", i, j), Where{doc.name});

  const io::Json& wheel = io::member(doc, doc.json, "wheel", "");
  m.wheel_radius_m = r.positive(wheel, "/wheel", "radius_m");
  m.wheel_gear_ratio = r.positive(wheel, "/wheel", "gear_ratio");
  m.wheel_max_speed_mps = r.positive(wheel, "/wheel", "max_speed_mps");

  const io::Json& hip = io::member(doc, doc.json, "hip", "");
  m.hip_belt_ratio = r.positive(hip, "/hip", "belt_ratio");
  m.hip_gear_ratio = r.positive(hip, "/hip", "gear_ratio");
  m.steer_min_rad = r.get(hip, "/hip", "steer_min_rad");
  m.steer_max_rad = r.get(hip, "/hip", "steer_max_rad");
  m.steer_rate_max_rad_s = r.positive(hip, "/hip", "steer_rate_max_rad_s");
  r.ordered("/hip/steer_min_rad, steer_max_rad", m.steer_min_rad, m.steer_max_rad);
  // every direction has theta0 or theta0 + pi inside a range at least pi wide
  if (m.steer_max_rad - m.steer_min_rad < std::numbers::pi)
    fail_data(fmt::format("/hip: steering range [{}, {}] rad is narrower than pi: expected at least half a turn, "
                          "so that every direction can be steered forward or reversed",
                          m.steer_min_rad, m.steer_max_rad),
              Where{doc.name});
  if (m.steer_min_rad > 0 || m.steer_max_rad < 0)
    fail_data(fmt::format("/hip: steering range [{}, {}] rad does not hold 0, the starting angle", m.steer_min_rad, m.steer_max_rad),
              Where{doc.name});

  const io::Json& leg = io::member(doc, doc.json, "leg", "");
  m.joint1_below_hip_m = r.get(leg, "/leg", "joint1_below_hip_m");
  if (m.joint1_below_hip_m < 0)
    fail_data(fmt::format("/leg/joint1_below_hip_m is {}: expected 0 or more", m.joint1_below_hip_m), Where{doc.name});
  m.link1_m = r.positive(leg, "/leg", "link1_m");
  m.link2_m = r.positive(leg, "/leg", "link2_m");
  m.theta1_min_rad = r.get(leg, "/leg", "theta1_min_rad");
  m.theta1_max_rad = r.get(leg, "/leg", "theta1_max_rad");
  m.theta2_min_rad = r.get(leg, "/leg", "theta2_min_rad");
  m.theta2_max_rad = r.get(leg, "/leg", "theta2_max_rad");
  r.ordered("/leg/theta1_min_rad, theta1_max_rad", m.theta1_min_rad, m.theta1_max_rad);
  r.ordered("/leg/theta2_min_rad, theta2_max_rad", m.theta2_min_rad, m.theta2_max_rad);
  m.knee_sign = r.get(leg, "/leg", "knee_sign");
  if (m.knee_sign != 1.0 && m.knee_sign != -1.0)
    fail_data(fmt::format("/leg/knee_sign is {}: expected 1 or -1", m.knee_sign), Where{doc.name});
  return m;
}

Model load_model(const std::string& name_or_path) {
  return parse_model(io::load_json(io::find_data(name_or_path, io::DataKind::model).string()));
}

} // namespace rig::kin
