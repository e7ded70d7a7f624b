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
double marked_value(const io::Document& doc, const char* key, double lo, double hi, bool lo_open = false) {
  const std::string path = fmt::format("/{}", key);
  const io::Json& entry = io::member(doc, doc.json, key, "");
  const io::Json& basis = io::member(doc, entry, "basis", path);
  if (!basis.is_string() || (basis != "paper" && basis != "estimate" && basis != "fitted"))
    fail_data(fmt::format("{}/basis: expected \"paper\", \"estimate\" or \"fitted\"", path), Where{doc.name});
  if (!io::member(doc, entry, "source", path).is_string()) fail_data(fmt::format("{}/source: expected a text", path), Where{doc.name});
  const double x = io::number(doc, io::member(doc, entry, "value", path), path + "/value");
  if (!((lo_open ? x > lo : x >= lo) && x <= hi))
    fail_data(fmt::format("{}/value is {}: expected a value in {}{}, {}]", path, io::number_for_message(x), lo_open ? "(" : "[",
                          io::number_for_message(lo), io::number_for_message(hi)),
              Where{doc.name});
  return x;
}

} // namespace

JointModel load_joint_model(const std::string& name_or_path) {
  const io::Document doc = io::load_json(io::find_data(name_or_path, io::DataKind::model).string());
  io::require_schema(doc, "rig.joint-rig/1");
  const double inf = HUGE_VAL;
  JointModel m;
  const io::Json& name = io::member(doc, doc.json, "name", "");
  if (!name.is_string()) fail_data("/name: expected a text", Where{doc.name});
  m.name = name.get<std::string>();
  m.stiffness_Nm_per_rad = marked_value(doc, "stiffness_Nm_per_rad", 0, inf, true);
  m.damping_Nms_per_rad = marked_value(doc, "damping_Nms_per_rad", 0, inf);
  m.friction_Nm = marked_value(doc, "friction_Nm", 0, inf);
  m.link_mass_kg = marked_value(doc, "link_mass_kg", 0, inf, true);
  m.radius_of_gyration_m = marked_value(doc, "radius_of_gyration_m", 0, 100, true);
  m.travel_rad = marked_value(doc, "travel_rad", 0, 100, true);
  m.release_angle_rad = marked_value(doc, "release_angle_rad", -m.travel_rad, m.travel_rad);
  m.sample_period_s = marked_value(doc, "sample_period_s", 0, 1, true);
  m.duration_s = marked_value(doc, "duration_s", 0, 600, true);
  m.paper_settle_time_s = marked_value(doc, "paper_settle_time_s", 0, inf, true);
  m.paper_rise_time_s = marked_value(doc, "paper_rise_time_s", 0, inf, true);
  return m;
}

} // namespace rig::sim
