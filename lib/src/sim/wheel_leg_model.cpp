// Reading the wheel-legged robot's dynamics from share/rig/wheel-leg.json. Every value of the
// dynamics' sections is {"value": x, "basis": "paper" | "estimate", "source": "..."}.
#include "rig/sim/wheel_leg_model.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "rig/io/data.hpp"
#include "rig/io/flag_checks.hpp"
#include "rig/io/json.hpp"

namespace rig::sim {

namespace {

// the marked value `key` of `section` ({"value", "basis", "source"}): its basis and source checked
io::Node marked(const io::Node& section, std::string_view key) {
  const io::Node e = section.at(key);
  if (!e.is_object()) e.refuse("expected {\"value\", \"basis\": \"paper\" or \"estimate\", \"source\"}");
  e.keys({"value", "basis", "source"});
  const io::Node basis = e.at("basis");
  const std::string b = basis.string();
  if (b != "paper" && b != "estimate") basis.refuse("expected \"paper\" or \"estimate\"");
  if (e.at("source").string().empty()) e.at("source").refuse("expected where the value comes from");
  return e.at("value");
}

// a value's range: (0, hi] when positive, else [0, hi]
struct Range {
  bool positive;
  double hi;
};
constexpr double inf = HUGE_VAL;
constexpr Range positive{true, inf}, non_negative{false, inf};
constexpr Range angle{true, 3.14}, period{true, 1}; // an angle within half a turn, a period up to 1 s
constexpr Range gain = non_negative;                 // a controller gain (0: that term off)

double number(const io::Node& section, std::string_view key, Range r) {
  const io::Node v = marked(section, key);
  const double x = r.positive ? v.positive() : v.non_negative();
  if (x > r.hi) v.refuse(fmt::format("expected at most {}", io::number_for_message(r.hi)));
  return x;
}

// a section's plain numbers: each key, the member it is read into and its range
template <class T>
struct Field {
  const char* key;
  double T::*member;
  Range range;
};

template <class T, std::size_t N>
void read(const io::Node& section, const Field<T> (&fields)[N], T& into) {
  for (const Field<T>& f : fields) into.*f.member = number(section, f.key, f.range);
}

using M = WheelLegModel;
constexpr Field<M> motor_fields[] = {
    {"supply_V", &M::supply_V, positive}, {"R_ohm", &M::R_ohm, positive}, {"friction_speed_rad_s", &M::friction_speed_rad_s, positive}};
constexpr Field<DcDrive> drive_fields[] = {
    {"k_Nm_per_A", &DcDrive::k_Nm_per_A, positive},
    {"Tq_Nm", &DcDrive::Tq_Nm, non_negative},
    {"Bv_Nms", &DcDrive::Bv_Nms, non_negative},
    {"reduction", &DcDrive::reduction, positive},
};
constexpr Field<M> spring_fields[] = {
    {"K_Nm_per_rad", &M::spring_K_Nm_per_rad, positive},
    {"B_Nms_per_rad", &M::spring_B_Nms_per_rad, non_negative},
    {"extension_max_rad", &M::spring_extension_max_rad, angle},
    {"end_switch_margin_rad", &M::end_switch_margin_rad, angle},
};
constexpr Field<M> contact_fields[] = {
    {"rubber_mu", &M::rubber_mu, {true, 3}},
    {"omni_lateral_mu", &M::omni_lateral_mu, non_negative},
    {"omni_rolling_mu", &M::omni_rolling_mu, non_negative},
    {"slip_speed_mps", &M::slip_speed_mps, positive},
    {"scrub_radius_m", &M::scrub_radius_m, non_negative},
    {"omni_behind_m", &M::omni_behind_m, non_negative},
    {"omni_above_m", &M::omni_above_m, non_negative},
    {"share_depth_m", &M::share_depth_m, positive},
};
using B = WheelLegBoards;
constexpr Field<B> board_fields[] = {
    // the physics step, the boards' periods and the leg bus's latency
    {"physics_step_s", &B::physics_step_s, {true, 0.1}},
    {"joint_period_s", &B::joint_period_s, period},
    {"hip_period_s", &B::hip_period_s, period},
    {"main_period_s", &B::main_period_s, period},
    {"bus_latency_s", &B::bus_latency_s, {false, 1}},
    {"leg_bus_baud", &B::leg_bus_baud, {true, 3e6}}, // the SAMD21's SERCOM at 48 MHz tops out at 3 Mbit/s
    // the hip's position loop and the wheel's speed loop
    {"hip_kp_V_per_rad", &B::hip_kp_V_per_rad, gain},
    {"hip_kd_Vs_per_rad", &B::hip_kd_Vs_per_rad, gain},
    {"hip_derivative_filter_s", &B::hip_derivative_filter_s, {false, 1}}, // 0: no filter; at most 1 s
    {"wheel_kp_Vs_per_rad", &B::wheel_kp_Vs_per_rad, gain},
    {"wheel_ki_V_per_rad", &B::wheel_ki_V_per_rad, gain},
    {"wheel_feedforward_Vs_per_rad", &B::wheel_feedforward_Vs_per_rad, gain},
    {"wheel_counts_per_turn", &B::wheel_counts_per_turn, {true, 1e6}},
};
using T = WheelLegTracker;
constexpr Field<T> tracker_fields[] = {
    {"speed_mps", &T::speed_mps, positive},
    {"end_speed_mps", &T::end_speed_mps, positive},
    {"line_slow_down_m", &T::line_slow_down_m, positive},
    {"arc_slow_down_m", &T::arc_slow_down_m, positive},
    {"stop_tolerance_m", &T::stop_tolerance_m, positive},
    {"line_k_lateral", &T::line_k_lateral, non_negative},
    {"line_k_heading", &T::line_k_heading, non_negative},
    {"arc_k_lateral", &T::arc_k_lateral, non_negative},
    {"arc_td_lateral_s", &T::arc_td_lateral_s, non_negative},
    {"arc_k_heading", &T::arc_k_heading, non_negative},
    {"arc_td_heading_s", &T::arc_td_heading_s, non_negative},
    {"pose_k_position_1_s", &T::pose_k_position_1_s, non_negative},
    {"pose_k_heading_1_s", &T::pose_k_heading_1_s, non_negative},
};

// the least-squares leg loads that carry the weight with no moment about the body origin
std::array<double, kin::leg_count> leg_loads(const kin::Model& k, double weight_N) {
  Eigen::Matrix<double, 3, kin::leg_count> a;
  for (int l = 0; l < kin::leg_count; ++l) {
    const auto& p = k.p_leg_body[static_cast<std::size_t>(l)];
    a.col(l) << 1.0, p.x(), p.y();
  }
  const Eigen::Vector3d b(weight_N, 0, 0);
  const Eigen::Vector4d n = a.transpose() * (a * a.transpose()).ldlt().solve(b);
  std::array<double, kin::leg_count> out{};
  for (int l = 0; l < kin::leg_count; ++l) out[static_cast<std::size_t>(l)] = n(l);
  return out;
}

// the masses, and the yaw inertia they give: the body as a uniform plate, each leg a point at its hip
void read_masses(const io::Node& mass, WheelLegModel& m) {
  mass.keys({"total_kg", "leg_kg", "body_length_m", "body_width_m", "link_inertia_kgm2"});
  m.mass_kg = number(mass, "total_kg", positive);
  m.leg_mass_kg = number(mass, "leg_kg", positive);
  if (!(4 * m.leg_mass_kg < m.mass_kg))
    mass.at("leg_kg").fail(fmt::format("four legs of {} kg weigh as much as the robot's {} kg: expected a lighter leg",
                                       io::number_for_message(m.leg_mass_kg), io::number_for_message(m.mass_kg)));
  const double body_kg = m.mass_kg - 4 * m.leg_mass_kg;
  const double length = number(mass, "body_length_m", positive), width = number(mass, "body_width_m", positive);
  m.yaw_inertia_kgm2 = body_kg * (length * length + width * width) / 12;
  for (const auto& p : m.kin.p_leg_body) m.yaw_inertia_kgm2 += m.leg_mass_kg * p.squaredNorm();
  m.link_inertia_kgm2 = number(mass, "link_inertia_kgm2", positive);
}

// the boards' periods run on whole milliseconds of their clocks and on whole physics steps
void check_periods(const io::Node& boards, const WheelLegBoards& b) {
  const auto whole = [](double x) { return std::abs(x - std::round(x)) <= 1e-9 * std::max(1.0, std::abs(x)); };
  for (const char* key : {"joint_period_s", "hip_period_s", "main_period_s", "bus_latency_s"}) {
    const io::Node v = boards.at(key).at("value");
    if (!whole(v.number() / 1e-3) || !whole(v.number() / b.physics_step_s))
      v.refuse("expected a whole number of milliseconds and of physics steps");
  }
}

} // namespace

WheelLegModel parse_wheel_leg_model(const io::Document& doc) {
  WheelLegModel m;
  m.kin = kin::parse_model(doc);
  const io::Node root = doc.root();
  m.name = root.at("name").string();
  read_masses(root.at("mass"), m);

  const io::Node motors = root.at("motors");
  motors.keys({"supply_V", "R_ohm", "friction_speed_rad_s", "joint1", "joint2", "hip", "wheel"});
  read(motors, motor_fields, m);
  for (auto [key, into] : {std::pair{"joint1", &m.joint1}, {"joint2", &m.joint2}, {"hip", &m.hip}, {"wheel", &m.wheel}}) {
    const io::Node drive = motors.at(key);
    drive.keys({"k_Nm_per_A", "Tq_Nm", "Bv_Nms", "reduction"});
    read(drive, drive_fields, *into);
  }

  const io::Node springs = root.at("spring_joints");
  springs.keys({"K_Nm_per_rad", "B_Nms_per_rad", "extension_max_rad", "end_switch_margin_rad", "encoder_counts"});
  read(springs, spring_fields, m);
  const io::Node counts = marked(springs, "encoder_counts");
  const double c = counts.in_range(2, 1 << 24);
  if (c != std::floor(c)) counts.refuse("expected a whole number of counts");
  m.encoder_counts = static_cast<unsigned>(c);

  const io::Node contact = root.at("contact");
  contact.keys({"rubber_mu", "omni_lateral_mu", "omni_rolling_mu", "slip_speed_mps", "scrub_radius_m", "omni_behind_m",
                "omni_above_m", "share_depth_m"});
  read(contact, contact_fields, m);

  const io::Node boards = root.at("boards");
  boards.keys({"physics_step_s", "joint_period_s", "hip_period_s", "main_period_s", "bus_latency_s", "leg_bus_baud", "joint1_design", "joint2_design",
               "hip_kp_V_per_rad", "hip_kd_Vs_per_rad", "hip_derivative_filter_s", "wheel_kp_Vs_per_rad",
               "wheel_ki_V_per_rad", "wheel_feedforward_Vs_per_rad", "wheel_counts_per_turn"});
  read(boards, board_fields, m.boards);
  m.boards.joint_designs = {marked(boards, "joint1_design").string(), marked(boards, "joint2_design").string()};
  check_periods(boards, m.boards);
  if (const io::Node baud = boards.at("leg_bus_baud").at("value"); m.boards.leg_bus_baud < 9600 || baud.number() != std::round(baud.number()))
    baud.refuse("expected a whole number of bits per second from 9600 to 3000000");

  const io::Node stance = root.at("stance");
  stance.keys({"height_m"});
  m.stance_height_m = number(stance, "height_m", positive);

  const io::Node tracker = root.at("tracker");
  tracker.keys({"speed_mps", "end_speed_mps", "line_slow_down_m", "arc_slow_down_m", "stop_tolerance_m", "line_k_lateral",
                "line_k_heading", "arc_k_lateral", "arc_td_lateral_s", "arc_k_heading", "arc_td_heading_s", "pose_k_position_1_s",
                "pose_k_heading_1_s"});
  read(tracker, tracker_fields, m.tracker);

  m.leg_load_N = leg_loads(m.kin, m.mass_kg * 9.80665);
  for (int l = 0; l < kin::leg_count; ++l)
    if (!(m.leg_load_N[static_cast<std::size_t>(l)] > 0))
      root.at("legs").fail(fmt::format("leg {} would carry no weight: expected the legs around the centre of mass (the body origin)", l));
  return m;
}

WheelLegModel load_wheel_leg_model(const std::string& name_or_path) {
  return parse_wheel_leg_model(io::load_data(name_or_path, io::DataKind::model));
}

} // namespace rig::sim
