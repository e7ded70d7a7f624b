#include "rig/kin/model.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "rig/io/cli.hpp"
#include "rig/io/json.hpp"

namespace rig::kin {

namespace {

void ordered(const io::Document& doc, std::string_view what, double lo, double hi) {
  if (!(lo < hi)) fail_data(fmt::format("{}: minimum {} is not below maximum {}", what, lo, hi), Where{doc.name});
}

} // namespace

Model parse_model(const io::Document& doc) {
  (void)io::accept_schema(doc, {"rig.wheel-leg-model/1", "rig.model/1"});
  const io::Node root = doc.root();
  root.keys({"name", "body", "legs", "wheel", "hip", "leg"});
  Model m;

  // the body's outline is for people (Table 1), not for the kinematics
  if (const auto body = root.find("body")) body->keys({"length_m", "width_m", "height_min_m", "height_max_m", "mass_kg", "top_above_hips_m"});

  // hip axes, in the leg order of Table 6
  const io::Node legs = root.at("legs");
  if (!legs.is_array() || legs.size() != leg_count)
    fail_data(fmt::format("/legs: expected an array of {} legs {{\"x_m\", \"y_m\"}}", leg_count), Where{doc.name});
  for (int l = 0; l < leg_count; ++l) {
    const io::Node leg = legs[static_cast<std::size_t>(l)];
    leg.keys({"x_m", "y_m"});
    m.p_leg_body[static_cast<std::size_t>(l)] = {leg.at("x_m").number(), leg.at("y_m").number()};
  }
  for (int i = 0; i < leg_count; ++i)
    for (int j = i + 1; j < leg_count; ++j)
      if ((m.p_leg_body[static_cast<std::size_t>(i)] - m.p_leg_body[static_cast<std::size_t>(j)]).norm() < 1e-6)
        fail_data(fmt::format("/legs: legs {} and {} are at the same place: expected distinct hip positions", i, j), Where{doc.name});

  const io::Node wheel = root.at("wheel");
  wheel.keys({"radius_m", "gear_ratio", "max_speed_mps"});
  m.wheel_radius_m = wheel.at("radius_m").positive();
  m.wheel_gear_ratio = wheel.at("gear_ratio").positive();
  m.wheel_max_speed_mps = wheel.at("max_speed_mps").positive();

  const io::Node hip = root.at("hip");
  hip.keys({"belt_ratio", "gear_ratio", "steer_min_rad", "steer_max_rad", "steer_rate_max_rad_s"});
  m.hip_belt_ratio = hip.at("belt_ratio").positive();
  m.hip_gear_ratio = hip.at("gear_ratio").positive();
  m.steer_min_rad = hip.at("steer_min_rad").number();
  m.steer_max_rad = hip.at("steer_max_rad").number();
  m.steer_rate_max_rad_s = hip.at("steer_rate_max_rad_s").positive();
  ordered(doc, "/hip/steer_min_rad, steer_max_rad", m.steer_min_rad, m.steer_max_rad);
  // every direction has theta0 or theta0 + pi inside a range at least pi wide
  if (m.steer_max_rad - m.steer_min_rad < std::numbers::pi)
    fail_data(fmt::format("/hip: steering range [{}, {}] rad is narrower than pi: expected at least half a turn, "
                          "so that every direction can be steered forward or reversed",
                          m.steer_min_rad, m.steer_max_rad),
              Where{doc.name});
  if (m.steer_min_rad > 0 || m.steer_max_rad < 0)
    fail_data(fmt::format("/hip: steering range [{}, {}] rad does not hold 0, the starting angle", m.steer_min_rad, m.steer_max_rad),
              Where{doc.name});

  const io::Node leg = root.at("leg");
  leg.keys({"joint1_below_hip_m", "link1_m", "link2_m", "theta1_min_rad", "theta1_max_rad", "theta2_min_rad", "theta2_max_rad",
            "knee_sign", "joint1_gear_ratio", "motor_gear_ratio"});
  m.joint1_below_hip_m = leg.at("joint1_below_hip_m").non_negative();
  m.link1_m = leg.at("link1_m").positive();
  m.link2_m = leg.at("link2_m").positive();
  m.theta1_min_rad = leg.at("theta1_min_rad").number();
  m.theta1_max_rad = leg.at("theta1_max_rad").number();
  m.theta2_min_rad = leg.at("theta2_min_rad").number();
  m.theta2_max_rad = leg.at("theta2_max_rad").number();
  ordered(doc, "/leg/theta1_min_rad, theta1_max_rad", m.theta1_min_rad, m.theta1_max_rad);
  ordered(doc, "/leg/theta2_min_rad, theta2_max_rad", m.theta2_min_rad, m.theta2_max_rad);
  m.knee_sign = leg.at("knee_sign").number();
  if (m.knee_sign != 1.0 && m.knee_sign != -1.0)
    fail_data(fmt::format("/leg/knee_sign is {}: expected 1 or -1", m.knee_sign), Where{doc.name});
  return m;
}

Model load_model(const std::string& name_or_path) {
  return parse_model(io::load_json(io::find_model(name_or_path).string()));
}

} // namespace rig::kin
