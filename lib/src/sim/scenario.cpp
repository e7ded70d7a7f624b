// Reading scenarios: a strict schema, so a misspelt key is an error at its line:col rather than
// silently ignored.
#include "rig/sim/scenario.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <utility>
#include <string_view>

#include <fmt/format.h>

#include "rig/io/data.hpp"
#include "rig/io/flag_checks.hpp"
#include "rig/io/json.hpp"

namespace rig::sim {

namespace {

using io::Node;

// a member that must be one of `names`, by index; absent: `fallback`
template <class E>
E choice(const Node& obj, std::string_view key, std::initializer_list<std::pair<std::string_view, E>> names, E fallback) {
  const auto v = obj.find(key);
  if (!v) return fallback;
  const std::string text = v->string();
  std::string list;
  for (const auto& [name, value] : names) {
    if (name == text) return value;
    list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", name);
  }
  v->fail(fmt::format("\"{}\": expected {}", text, list));
}

std::array<double, 4> four(const Node& obj, std::string_view key) {
  std::array<double, 4> out{};
  if (const auto v = obj.find(key)) {
    const Eigen::VectorXd x = v->vector(4);
    for (int i = 0; i < 4; ++i) out[static_cast<std::size_t>(i)] = x[i];
  }
  return out;
}

ScenarioEvent parse_event(const Node& e) {
  if (!e.is_object()) e.fail("expected an object");
  ScenarioEvent ev;
  const std::string type = e.optional<std::string>("type", "");
  ev.t_s = e.optional("t", 0.0);
  if (!(ev.t_s >= 0)) e.at("t").fail("expected a time >= 0");
  if (type == "force") {
    e.keys({"type", "t", "duration_s", "f_world_N"});
    if (!e.has("f_world_N")) e.fail("missing \"f_world_N\": expected [fx, fy] in N");
    const Eigen::VectorXd f = e.at("f_world_N").vector(2);
    ev.kind = ScenarioEvent::Kind::force;
    ev.fx_N = f[0];
    ev.fy_N = f[1];
  } else if (type == "torque") {
    e.keys({"type", "t", "duration_s", "torque_Nm"});
    ev.kind = ScenarioEvent::Kind::torque;
    ev.torque_Nm = e.optional("torque_Nm", 0.0);
  } else if (type == "random_force") {
    e.keys({"type", "t", "duration_s", "sigma_N", "sigma_Nm"});
    ev.kind = ScenarioEvent::Kind::random_force;
    ev.sigma_N = e.optional("sigma_N", 0.0);
    ev.sigma_Nm = e.optional("sigma_Nm", 0.0);
    if (!(ev.sigma_N >= 0 && ev.sigma_Nm >= 0)) e.fail("sigma_N and sigma_Nm must be >= 0");
  } else if (type == "valve_fault") {
    e.keys({"type", "t", "valve", "mode"});
    ev.kind = ScenarioEvent::Kind::valve_fault;
    ev.valve = choice<int>(e, "valve", {{"+x", 0}, {"-x", 1}, {"+y", 2}, {"-y", 3}}, -1);
    if (ev.valve < 0) e.fail("missing \"valve\": expected \"+x\", \"-x\", \"+y\" or \"-y\"");
    if (!e.has("mode")) e.fail("missing \"mode\": expected \"stuck_open\", \"stuck_closed\" or \"ok\"");
    ev.fault = choice<ValveFault>(e, "mode", {{"stuck_open", ValveFault::stuck_open}, {"stuck_closed", ValveFault::stuck_closed}, {"ok", ValveFault::none}},
                                  ValveFault::none);
  } else if (type == "command") {
    e.keys({"type", "t", "line"});
    ev.kind = ScenarioEvent::Kind::command;
    ev.line = e.optional<std::string>("line", "");
  } else {
    (e.has("type") ? e.at("type") : e)
        .fail(fmt::format("\"{}\": expected \"force\", \"torque\", \"random_force\", \"valve_fault\" or \"command\"", type));
  }
  ev.duration_s = e.optional("duration_s", ev.duration_s);
  if (!(ev.duration_s > 0)) e.at("duration_s").fail("expected a duration > 0");
  return ev;
}

template <class E>
E sensing(const Node& obj, const char* key) {
  return choice<E>(obj, key, {{"ideal", E::ideal}, {"imu", E::imu}, {"tracker", E::tracker}}, E::ideal);
}

Scenario parse(const io::Document& doc) {
  io::require_schema(doc, "rig.scenario/1");
  const Node j = doc.root();
  j.keys({"name", "initial", "sensing", "board", "surface", "thrusters", "imu", "driver", "start_s", "hold_s", "events"});
  Scenario s;
  s.name = j.optional<std::string>("name", "unnamed");
  s.start_s = j.optional("start_s", 0.0);
  s.hold_s = j.optional("hold_s", 0.0);
  if (!(s.start_s >= 0) || !(s.hold_s >= 0)) j.fail("start_s and hold_s must be >= 0");
  if (const auto it = j.find("initial")) {
    it->keys({"x", "y", "theta", "vx", "vy", "omega", "wheel_rad_s"});
    s.initial.x = it->optional("x", 0.0);
    s.initial.y = it->optional("y", 0.0);
    s.initial.theta = it->optional("theta", 0.0);
    s.initial.vx = it->optional("vx", 0.0);
    s.initial.vy = it->optional("vy", 0.0);
    s.initial.omega = it->optional("omega", 0.0);
    s.initial.wheel_rad_s = it->optional("wheel_rad_s", 0.0);
  }
  if (const auto it = j.find("sensing")) {
    it->keys({"position", "attitude"});
    s.position = sensing<PositionSensing>(*it, "position");
    s.attitude = sensing<AttitudeSensing>(*it, "attitude");
  }
  if (const auto it = j.find("board")) {
    it->keys({"cutoff", "actuation"});
    s.cutoff = it->optional("cutoff", false);
    s.actuation = it->optional("actuation", true);
  }
  if (const auto it = j.find("driver")) {
    it->keys({"min_speed"});
    s.driver_min_speed = it->optional("min_speed", true);
  }
  if (const auto it = j.find("surface")) {
    it->keys({"drag_N_per_m_s", "drag_Nm_per_rad_s", "slope", "slope_gradient_per_m"});
    s.surface.drag_N_per_m_s = it->optional("drag_N_per_m_s", 0.0);
    s.surface.drag_Nm_per_rad_s = it->optional("drag_Nm_per_rad_s", 0.0);
    if (const auto sl = it->find("slope")) {
      const Eigen::VectorXd v = sl->vector(2);
      s.surface.slope = {v[0], v[1]};
    }
    if (const auto g = it->find("slope_gradient_per_m")) {
      const Eigen::MatrixXd G = g->matrix(2, 2);
      s.surface.slope_gradient_per_m = {{{G(0, 0), G(0, 1)}, {G(1, 0), G(1, 1)}}};
    }
  }
  if (const auto it = j.find("thrusters")) {
    it->keys({"asymmetry", "misalignment_rad"});
    s.thrusters.asymmetry = four(*it, "asymmetry");
    s.thrusters.misalignment_rad = four(*it, "misalignment_rad");
  }
  if (const auto it = j.find("imu")) {
    it->keys({"gyro_bias_rad_s", "accel_bias_m_s2"});
    s.gyro_bias_rad_s = it->optional("gyro_bias_rad_s", 0.0);
    s.accel_bias_m_s2 = it->optional("accel_bias_m_s2", 0.0);
  }
  if (const auto it = j.find("events"))
    for (const Node& e : it->items(-1, "events")) s.events.push_back(parse_event(e));
  return s;
}

} // namespace

Scenario parse_scenario(const std::string& text, const std::string& name) { return parse(io::parse_json(text, name)); }

namespace {

// former names of shipped scenarios, still accepted
std::string current_name(const std::string& name) {
  if (name == "rotation-ideal-driver" || name == "rotation-ideal-driver.json") return "chapter4-model";
  return name;
}

} // namespace

std::filesystem::path find_scenario(const std::string& name_or_path) {
  // a file as given, else share/rig/scenarios/NAME.json (io::find_data)
  std::error_code ec;
  const bool file = std::filesystem::is_regular_file(name_or_path, ec);
  return io::find_data(file ? name_or_path : current_name(name_or_path), io::DataKind::scenario);
}

Scenario load_scenario(const std::string& name_or_path) { return parse(io::load_json(find_scenario(name_or_path).string())); }

Scenario parse_scenario(const io::Document& doc) { return parse(doc); }

} // namespace rig::sim
