// Reading a wheel-leg scenario through the strict JSON layer: every event's keys by its type.
#include "rig/sim/wheel_leg_scenario.hpp"

#include <fmt/format.h>

#include "rig/io/data.hpp"
#include "rig/io/json.hpp"

namespace rig::sim {

namespace {

// the leg (0..3) and joint (1 or 2) an event names
void place(const io::Node& e, WheelLegEvent& ev) {
  const io::Node leg = e.at("leg"), joint = e.at("joint");
  const double l = leg.in_range(0, 3), j = joint.in_range(1, 2);
  if (l != static_cast<int>(l)) leg.refuse("expected a leg 0, 1, 2 or 3");
  if (j != static_cast<int>(j)) joint.refuse("expected joint 1 or 2");
  ev.leg = static_cast<int>(l);
  ev.joint = static_cast<int>(j);
}

WheelLegEvent parse_event(const io::Node& e) {
  if (!e.is_object()) e.refuse("expected an event object with a \"type\"");
  WheelLegEvent ev;
  const io::Node type = e.at("type");
  const std::string kind = type.string();
  ev.t_s = e.at("t_s").non_negative();
  const auto duration = [&] {
    if (const auto d = e.find("duration_s")) ev.duration_s = d->positive();
  };
  if (kind == "push") {
    e.keys({"type", "t_s", "duration_s", "f_world_N", "torque_Nm"});
    ev.kind = WheelLegEvent::Kind::push;
    duration();
    if (const auto f = e.find("f_world_N")) {
      const Eigen::VectorXd v = f->vector(2);
      ev.fx_N = v[0];
      ev.fy_N = v[1];
    }
    if (const auto q = e.find("torque_Nm")) ev.torque_Nm = q->number();
  } else if (kind == "joint_load") {
    e.keys({"type", "t_s", "duration_s", "leg", "joint", "torque_Nm"});
    ev.kind = WheelLegEvent::Kind::joint_load;
    duration();
    place(e, ev);
    ev.torque_Nm = e.at("torque_Nm").number();
  } else if (kind == "end_switch") {
    e.keys({"type", "t_s", "leg", "joint", "side"});
    ev.kind = WheelLegEvent::Kind::end_switch;
    place(e, ev);
    const io::Node side = e.at("side");
    const std::string s = side.string();
    if (s != "low" && s != "high") side.refuse("expected \"low\" or \"high\"");
    ev.high = s == "high";
  } else if (kind == "posture") {
    e.keys({"type", "t_s", "height_m"});
    ev.kind = WheelLegEvent::Kind::posture;
    ev.height_m = e.at("height_m").positive();
  } else {
    type.refuse("expected \"push\", \"joint_load\", \"end_switch\" or \"posture\"");
  }
  return ev;
}

} // namespace

WheelLegScenario load_wheel_leg_scenario(const std::string& name_or_path) {
  return parse_wheel_leg_scenario(io::load_data(name_or_path, io::DataKind::scenario));
}

WheelLegScenario parse_wheel_leg_scenario(const io::Document& doc) {
  io::require_schema(doc, "rig.wheel-leg-scenario/1");
  const io::Node root = doc.root();
  root.keys({"schema", "name", "events"});
  WheelLegScenario s;
  s.name = root.at("name").string();
  for (const io::Node& e : root.at("events").items(-1, "events")) s.events.push_back(parse_event(e));
  return s;
}

} // namespace rig::sim
