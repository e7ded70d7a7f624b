// Reading scenarios: a strict schema, so a misspelt key is an error rather than silently ignored.
#include "rig/sim/scenario.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <string_view>

#include <fmt/format.h>

#include "rig/io/data.hpp"
#include "rig/io/flag_checks.hpp"
#include "rig/io/json.hpp"

namespace rig::sim {

namespace {

using io::Json;

struct Parser {
  const io::Document& doc;

  [[noreturn]] void fail(const std::string& path, const std::string& what) const { fail_data(fmt::format("{}: {}", path, what), Where{doc.name}); }

  // every key of `obj` must be one of `allowed`
  void keys(const Json& obj, const std::string& path, std::initializer_list<std::string_view> allowed) const {
    if (!obj.is_object()) fail(path, "expected an object");
    for (const auto& [k, v] : obj.items()) {
      bool ok = false;
      for (auto a : allowed) ok = ok || a == k;
      if (!ok) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(path, fmt::format("unknown key \"{}\": expected one of {}", k, list));
      }
    }
  }
  double num(const Json& obj, const std::string& path, const char* key, double def) const {
    const auto it = obj.find(key);
    if (it == obj.end()) return def;
    return io::number(doc, *it, path + "/" + key);
  }
  bool flag(const Json& obj, const std::string& path, const char* key, bool def) const {
    const auto it = obj.find(key);
    if (it == obj.end()) return def;
    if (!it->is_boolean()) fail(path + "/" + key, "expected true or false");
    return it->get<bool>();
  }
  std::string str(const Json& obj, const std::string& path, const char* key, const std::string& def) const {
    const auto it = obj.find(key);
    if (it == obj.end()) return def;
    if (!it->is_string()) fail(path + "/" + key, "expected a string");
    return it->get<std::string>();
  }
  std::array<double, 4> four(const Json& obj, const std::string& path, const char* key) const {
    std::array<double, 4> out{};
    const auto it = obj.find(key);
    if (it == obj.end()) return out;
    const Eigen::VectorXd v = io::vector(doc, *it, path + "/" + key, 4);
    for (int i = 0; i < 4; ++i) out[static_cast<std::size_t>(i)] = v[i];
    return out;
  }
};

int valve_index(const Parser& p, const std::string& path, const std::string& name) {
  if (name == "+x") return 0;
  if (name == "-x") return 1;
  if (name == "+y") return 2;
  if (name == "-y") return 3;
  p.fail(path, fmt::format("valve \"{}\": expected \"+x\", \"-x\", \"+y\" or \"-y\"", name));
}

ScenarioEvent parse_event(const Parser& p, const Json& e, const std::string& path) {
  ScenarioEvent ev;
  const std::string type = p.str(e, path, "type", "");
  ev.t_s = p.num(e, path, "t", 0);
  if (!(ev.t_s >= 0)) p.fail(path + "/t", "expected a time >= 0");
  if (type == "force") {
    p.keys(e, path, {"type", "t", "duration_s", "f_world_N", "note"});
    const auto it = e.find("f_world_N");
    if (it == e.end()) p.fail(path, "missing \"f_world_N\": expected [fx, fy] in N");
    const Eigen::VectorXd f = io::vector(p.doc, *it, path + "/f_world_N", 2);
    ev.kind = ScenarioEvent::Kind::force;
    ev.fx_N = f[0];
    ev.fy_N = f[1];
  } else if (type == "torque") {
    p.keys(e, path, {"type", "t", "duration_s", "torque_Nm", "note"});
    ev.kind = ScenarioEvent::Kind::torque;
    ev.torque_Nm = p.num(e, path, "torque_Nm", 0);
  } else if (type == "random_force") {
    p.keys(e, path, {"type", "t", "duration_s", "sigma_N", "sigma_Nm", "note"});
    ev.kind = ScenarioEvent::Kind::random_force;
    ev.sigma_N = p.num(e, path, "sigma_N", 0);
    ev.sigma_Nm = p.num(e, path, "sigma_Nm", 0);
    if (!(ev.sigma_N >= 0 && ev.sigma_Nm >= 0)) p.fail(path, "sigma_N and sigma_Nm must be >= 0");
  } else if (type == "valve_fault") {
    p.keys(e, path, {"type", "t", "valve", "mode", "note"});
    ev.kind = ScenarioEvent::Kind::valve_fault;
    ev.valve = valve_index(p, path + "/valve", p.str(e, path, "valve", ""));
    const std::string mode = p.str(e, path, "mode", "");
    if (mode == "stuck_open") ev.fault = ValveFault::stuck_open;
    else if (mode == "stuck_closed") ev.fault = ValveFault::stuck_closed;
    else if (mode == "ok") ev.fault = ValveFault::none;
    else p.fail(path + "/mode", fmt::format("\"{}\": expected \"stuck_open\", \"stuck_closed\" or \"ok\"", mode));
  } else if (type == "command") {
    p.keys(e, path, {"type", "t", "line", "note"});
    ev.kind = ScenarioEvent::Kind::command;
    ev.line = p.str(e, path, "line", "");
  } else {
    p.fail(path + "/type", fmt::format("\"{}\": expected \"force\", \"torque\", \"random_force\", \"valve_fault\" or \"command\"", type));
  }
  ev.duration_s = p.num(e, path, "duration_s", ev.duration_s);
  if (!(ev.duration_s > 0)) p.fail(path + "/duration_s", "expected a duration > 0");
  return ev;
}

template <class E>
E sensing(const Parser& p, const Json& obj, const std::string& path, const char* key) {
  const std::string v = p.str(obj, path, key, "ideal");
  if (v == "ideal") return E::ideal;
  if (v == "imu") return E::imu;
  if (v == "tracker") return E::tracker;
  p.fail(path + "/" + key, fmt::format("\"{}\": expected \"ideal\", \"imu\" or \"tracker\"", v));
}

Scenario parse(const io::Document& doc) {
  io::require_schema(doc, "rig.scenario/1");
  const Parser p{doc};
  const Json& j = doc.json;
  p.keys(j, "/", {"schema", "name", "note", "initial", "sensing", "board", "surface", "thrusters", "imu", "driver", "start_s", "hold_s", "events"});
  Scenario s;
  s.name = p.str(j, "", "name", "unnamed");
  s.start_s = p.num(j, "", "start_s", 0);
  s.hold_s = p.num(j, "", "hold_s", 0);
  if (!(s.start_s >= 0) || !(s.hold_s >= 0)) p.fail("/", "start_s and hold_s must be >= 0");
  if (auto it = j.find("initial"); it != j.end()) {
    p.keys(*it, "/initial", {"x", "y", "theta", "vx", "vy", "omega", "wheel_rad_s"});
    s.initial.x = p.num(*it, "/initial", "x", 0);
    s.initial.y = p.num(*it, "/initial", "y", 0);
    s.initial.theta = p.num(*it, "/initial", "theta", 0);
    s.initial.vx = p.num(*it, "/initial", "vx", 0);
    s.initial.vy = p.num(*it, "/initial", "vy", 0);
    s.initial.omega = p.num(*it, "/initial", "omega", 0);
    s.initial.wheel_rad_s = p.num(*it, "/initial", "wheel_rad_s", 0);
  }
  if (auto it = j.find("sensing"); it != j.end()) {
    p.keys(*it, "/sensing", {"position", "attitude"});
    s.position = sensing<PositionSensing>(p, *it, "/sensing", "position");
    s.attitude = sensing<AttitudeSensing>(p, *it, "/sensing", "attitude");
  }
  if (auto it = j.find("board"); it != j.end()) {
    p.keys(*it, "/board", {"cutoff", "actuation"});
    s.cutoff = p.flag(*it, "/board", "cutoff", false);
    s.actuation = p.flag(*it, "/board", "actuation", true);
  }
  if (auto it = j.find("driver"); it != j.end()) {
    p.keys(*it, "/driver", {"min_speed"});
    s.driver_min_speed = p.flag(*it, "/driver", "min_speed", true);
  }
  if (auto it = j.find("surface"); it != j.end()) {
    p.keys(*it, "/surface", {"drag_N_per_m_s", "drag_Nm_per_rad_s", "slope", "slope_gradient_per_m", "note"});
    s.surface.drag_N_per_m_s = p.num(*it, "/surface", "drag_N_per_m_s", 0);
    s.surface.drag_Nm_per_rad_s = p.num(*it, "/surface", "drag_Nm_per_rad_s", 0);
    if (auto sl = it->find("slope"); sl != it->end()) {
      const Eigen::VectorXd v = io::vector(doc, *sl, "/surface/slope", 2);
      s.surface.slope = {v[0], v[1]};
    }
    if (auto g = it->find("slope_gradient_per_m"); g != it->end()) {
      const Eigen::MatrixXd G = io::matrix(doc, *g, "/surface/slope_gradient_per_m", 2, 2);
      s.surface.slope_gradient_per_m = {{{G(0, 0), G(0, 1)}, {G(1, 0), G(1, 1)}}};
    }
  }
  if (auto it = j.find("thrusters"); it != j.end()) {
    p.keys(*it, "/thrusters", {"asymmetry", "misalignment_rad", "note"});
    s.thrusters.asymmetry = p.four(*it, "/thrusters", "asymmetry");
    s.thrusters.misalignment_rad = p.four(*it, "/thrusters", "misalignment_rad");
  }
  if (auto it = j.find("imu"); it != j.end()) {
    p.keys(*it, "/imu", {"gyro_bias_rad_s", "accel_bias_m_s2"});
    s.gyro_bias_rad_s = p.num(*it, "/imu", "gyro_bias_rad_s", 0);
    s.accel_bias_m_s2 = p.num(*it, "/imu", "accel_bias_m_s2", 0);
  }
  if (auto it = j.find("events"); it != j.end()) {
    if (!it->is_array()) p.fail("/events", "expected an array of events");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string path = fmt::format("/events/{}", i);
      if (!(*it)[i].is_object()) p.fail(path, "expected an object");
      s.events.push_back(parse_event(p, (*it)[i], path));
    }
  }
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

Scenario load_scenario(const std::string& name_or_path) {
  // a file as given, else share/rig/scenarios/NAME.json (io::find_data)
  std::error_code ec;
  const bool file = std::filesystem::is_regular_file(name_or_path, ec);
  return parse(io::load_json(io::find_data(file ? name_or_path : current_name(name_or_path), io::DataKind::scenario).string()));
}

} // namespace rig::sim
