// Reading share/rig/joint-rig.json: each value is {"value": x, "basis": "paper" | "estimate" |
// "fitted", "source": "..."}, named by its JSON path in errors.
#include "rig/sim/joint_model.hpp"

#include <cmath>

#include <fmt/format.h>

#include "rig/io/data.hpp"
#include "rig/io/flag_checks.hpp"
#include "rig/io/json.hpp"

namespace rig::sim {

namespace {

// one marked value in [lo, hi] (lo_open: > lo)
double marked_value(const io::Node& root, const char* key, double lo, double hi, bool lo_open = false) {
  const io::Node entry = root.at(key);
  entry.keys({"value", "basis", "source"});
  const std::string basis = entry.at("basis").string();
  if (basis != "paper" && basis != "estimate" && basis != "fitted") entry.at("basis").refuse("expected \"paper\", \"estimate\" or \"fitted\"");
  (void)entry.at("source").string();
  const io::Node value = entry.at("value");
  const double x = value.number();
  if (!((lo_open ? x > lo : x >= lo) && x <= hi))
    value.refuse(fmt::format("expected a value in {}{}, {}]", lo_open ? "(" : "[", io::number_for_message(lo), io::number_for_message(hi)));
  return x;
}

} // namespace

JointModel load_joint_model(const std::string& name_or_path) { return parse_joint_model(io::load_data(name_or_path, io::DataKind::model)); }

JointModel parse_joint_model(const io::Document& doc) {
  io::require_schema(doc, "rig.joint-rig/1");
  const io::Node root = doc.root();
  root.keys({"schema", "name", "stiffness_Nm_per_rad", "damping_Nms_per_rad", "friction_Nm", "link_mass_kg",
             "radius_of_gyration_m", "travel_rad", "release_angle_rad", "sample_period_s", "duration_s",
             "paper_settle_time_s", "paper_rise_time_s"});
  const double inf = HUGE_VAL;
  JointModel m;
  m.name = root.at("name").string();
  m.stiffness_Nm_per_rad = marked_value(root, "stiffness_Nm_per_rad", 0, inf, true);
  m.damping_Nms_per_rad = marked_value(root, "damping_Nms_per_rad", 0, inf);
  m.friction_Nm = marked_value(root, "friction_Nm", 0, inf);
  m.link_mass_kg = marked_value(root, "link_mass_kg", 0, inf, true);
  m.radius_of_gyration_m = marked_value(root, "radius_of_gyration_m", 0, 100, true);
  m.travel_rad = marked_value(root, "travel_rad", 0, 100, true);
  m.release_angle_rad = marked_value(root, "release_angle_rad", -m.travel_rad, m.travel_rad);
  m.sample_period_s = marked_value(root, "sample_period_s", 0, 1, true);
  m.duration_s = marked_value(root, "duration_s", 0, 600, true);
  m.paper_settle_time_s = marked_value(root, "paper_settle_time_s", 0, inf, true);
  m.paper_rise_time_s = marked_value(root, "paper_rise_time_s", 0, inf, true);
  return m;
}

} // namespace rig::sim
