// share/rig/wheel-leg.json and the checks on a model document.
#include <algorithm>
#include <numbers>
#include <string>

#include <doctest/doctest.h>
#include <fmt/format.h>

#include "rig/io/data.hpp"
#include "rig/io/json.hpp"
#include "rig/kin/model.hpp"

using namespace rig::kin;

namespace {
rig::io::Document shipped() { return rig::io::load_json(rig::io::find_data("wheel-leg", rig::io::DataKind::model).string()); }

// the document as text again, so that its places are those of the changed text
std::string error_of(const rig::io::Document& changed, rig::Exit expected = rig::Exit::data) {
  try {
    parse_model(rig::io::parse_json(changed.json.dump(2), changed.name));
  } catch (const rig::Error& e) {
    CHECK(e.code() == expected);
    return e.message();
  }
  return {};
}
} // namespace

TEST_CASE("the shipped model: Table 6's leg layout, Table 2's wheel, section 2.1's belt") {
  const Model m = load_model("wheel-leg");
  // leg 0 (a, -b), leg 1 (a, b), leg 2 (-a, b), leg 3 (-a, -b)
  const double a = m.p_leg_body[0].x(), b = -m.p_leg_body[0].y();
  CHECK(a > 0);
  CHECK(b > 0);
  CHECK(m.p_leg_body[1] == Eigen::Vector2d(a, b));
  CHECK(m.p_leg_body[2] == Eigen::Vector2d(-a, b));
  CHECK(m.p_leg_body[3] == Eigen::Vector2d(-a, -b));
  // inside Table 1's 0.850 x 0.465 m outline
  CHECK(2 * a < 0.850);
  CHECK(2 * b < 0.465);
  CHECK(m.wheel_radius_m == 0.05);
  CHECK(m.hip_belt_ratio == 4);
  // the straight legs give Table 1's maximum height, with the body's top above the hips
  const auto& j = shipped().json;
  const double top = j["body"]["top_above_hips_m"].get<double>();
  CHECK(top + m.joint1_below_hip_m + m.link1_m + m.link2_m + m.wheel_radius_m == doctest::Approx(0.505));
  CHECK(j["leg"]["joint1_gear_ratio"].get<double>() == 3.2);
}

TEST_CASE("a model with a missing field is a data error naming it") {
  auto doc = shipped();
  doc.json["wheel"].erase("radius_m");
  CHECK(error_of(doc).find("/wheel: missing member \"radius_m\"") != std::string::npos);
  auto no_hip = shipped();
  no_hip.json.erase("hip");
  CHECK(error_of(no_hip).find("missing member \"hip\"") != std::string::npos);
  auto leg = shipped();
  leg.json["legs"][2].erase("y_m");
  CHECK(error_of(leg).find("/legs/2: missing member \"y_m\"") != std::string::npos);
}

TEST_CASE("a model with bad values is a data error saying what was expected") {
  auto three = shipped();
  three.json["legs"].erase(3);
  CHECK(error_of(three).find("expected an array of 4 legs") != std::string::npos);
  auto negative = shipped();
  negative.json["wheel"]["radius_m"] = -0.05;
  CHECK(error_of(negative).find("expected a positive number") != std::string::npos);
  auto narrow = shipped();
  narrow.json["hip"]["steer_min_rad"] = -1.0;
  narrow.json["hip"]["steer_max_rad"] = 1.0;
  CHECK(error_of(narrow).find("narrower than pi") != std::string::npos);
  auto same = shipped();
  same.json["legs"][1] = same.json["legs"][0];
  CHECK(error_of(same).find("same place") != std::string::npos);
  auto knee = shipped();
  knee.json["leg"]["knee_sign"] = 0.5;
  CHECK(error_of(knee).find("knee_sign") != std::string::npos);
  auto schema = shipped();
  schema.json["schema"] = "rig.gains/1";
  CHECK(error_of(schema).find("schema") != std::string::npos);
}

TEST_CASE("a model that is not there exits 66") {
  try {
    load_model("no-such-robot");
    FAIL("expected an error");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::no_input);
  }
}

TEST_CASE("a model with a duplicate or unknown key is refused at the key's line:col") {
  const auto diagnostic = [](const std::string& text) {
    try {
      parse_model(rig::io::parse_json(text, "m.json"));
    } catch (const rig::Error& e) {
      return e.diagnostic("kin-solve");
    }
    return std::string();
  };
  std::string text = shipped().json.dump(2);
  const auto at = text.find("\"radius_m\"");
  std::string dup = text;
  dup.insert(at, "\"radius_m\": 1, ");
  CHECK(diagnostic(dup).find("/wheel: duplicate key \"radius_m\"") != std::string::npos);
  std::string unknown = text;
  unknown.replace(at, 10, "\"radius_mm\"");
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  const auto col = at - text.rfind('\n', at);
  CHECK(diagnostic(unknown) == fmt::format("kin-solve: m.json:{}:{}: /wheel: unknown key \"radius_mm\": did you mean \"radius_m\"? "
                                           "expected one of radius_m, gear_ratio, max_speed_mps",
                                           line, col));
}

TEST_CASE("the former schema rig.model/1 is still read as a wheel-leg model") {
  auto old = shipped();
  old.json["schema"] = "rig.model/1";
  CHECK(error_of(old).empty());
  old.json["schema"] = "rig.airsat-model/1";
  CHECK(error_of(old).find("expected \"rig.wheel-leg-model/1\" or \"rig.model/1\"") != std::string::npos);
}
