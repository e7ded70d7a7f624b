// sim-run wheel-leg on the generic loop. A loop tick is one physics step (1 kHz); each board runs
// on its own clock within it, as on the robot: the spring-joint boards (firmware/joint) every
// joint period, the hip/wheel boards (firmware/hip) every hip period, the main board
// (firmware/mainboard) every main period. The main board takes the boards' state messages, runs
// the tracker or the commanded twist and sends each board its reference, which arrives one bus
// latency later (rigfw/leg_messages.hpp, carried in-process). A board's fault stops the robot.
#include "rig/sim/wheel_leg_run.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "hip/hip_app.hpp"
#include "joint/joint_app.hpp"
#include "mainboard/mainboard_app.hpp"
#include "rig/io/data.hpp"
#include "rig/io/error.hpp"
#include "rig/io/json.hpp"
#include "rig/kin/odometry.hpp"
#include "rig/kin/posture.hpp"
#include "rig/sim/loop.hpp"
#include "rig/sim/wheel_leg_plant.hpp"
#include "righost/hip_host.hpp"
#include "righost/joint_host.hpp"
#include "wheel_leg_board_configs.hpp"
#include "wheel_leg_joint_gains.hpp"

namespace rig::sim {

namespace {

constexpr int legs = kin::leg_count;
using Leg = std::size_t;
using References = std::array<rigfw::LegReference<double>, legs>;

// one spring joint's board: the host hal and the app on it
struct JointBoard {
  righost::JointHost<double> host;
  std::optional<joint::App<double>> app;
};

// one leg's hip/wheel board
struct HipBoard {
  righost::HipHost<double> host;
  std::optional<hip::App<double>> app;
};

struct WheelLegSim {
  WheelLegState phys;
  WheelLegInputs in;
  WheelLegOutputs out;
  WheelLegPosture posture; // at the last log row
  std::array<std::array<JointBoard, wheel_leg_joints>, legs> joints;
  std::array<HipBoard, legs> hips;
  std::optional<mainboard::App<double>> main;
  std::array<std::array<bool, wheel_leg_joints>, legs> switch_low{}, switch_high{};
  std::deque<std::pair<std::int64_t, References>> bus; // (tick it arrives, what)
  double height_m = 0;       // the posture the main board holds
  double wheel_radius_m = 0; // for the wheel's reference as a rim speed
  kin::Twist twist_ref;    // what the main board commands
  kin::Pose ref_pose;      // twist command: the commanded twist integrated from the start pose
  double e_cross = 0, e_theta = 0;
  double position_error = 0; // the summary's: the distance to the path, or to a trajectory's reference point
  double phase = 0;        // the tracker's phase (rigfw::TrackPhase)
  bool following = true;   // errors are taken while the robot follows its command
  std::optional<double> reached_s, reached_distance_m;
  std::vector<WheelLegFault> faults;
  double sum_cross = 0, sum_theta = 0, max_cross = 0, max_theta = 0;
  std::int64_t samples = 0;
};

double wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

// log columns, one table; a leg's column is a template on its leg
using Column = LogColumn<WheelLegSim>;
template <int L> double steer(const WheelLegSim& s) { return s.phys.hip_rad[L]; }
template <int L> double wheel(const WheelLegSim& s) { return s.out.legs[L].rim_mps; }
template <int L, int J> double link(const WheelLegSim& s) { return s.phys.joints[L][J].theta_j_rad; }
template <int L, int J> double motor(const WheelLegSim& s) { return s.phys.joints[L][J].theta_m_rad; }
template <int L, int J> double spring(const WheelLegSim& s) { return s.phys.joints[L][J].theta_m_rad - s.phys.joints[L][J].theta_j_rad; }
template <int L, int J> double volts(const WheelLegSim& s) { return s.in.legs[L].joint_V[J]; }
template <int L, int J> double amps(const WheelLegSim& s) { return s.out.legs[L].joint[J].current_A; }
template <int L, int J> double board(const WheelLegSim& s) { return static_cast<double>(s.joints[L][J].app->state()); }
template <int L> double hip_board(const WheelLegSim& s) { return static_cast<double>(s.hips[L].app->state()); }
template <int L> double hip_V(const WheelLegSim& s) { return s.in.legs[L].hip_V; }
template <int L> double wheel_V(const WheelLegSim& s) { return s.in.legs[L].wheel_V; }
template <int L> double omni_N(const WheelLegSim& s) { return s.out.legs[L].omni_N; }
// the references the leg's boards follow: the hip's after its smoothing, the wheel's at the rim, the links'
template <int L> double steer_ref(const WheelLegSim& s) { return s.hips[L].app->telemetry().hip_smoothed_rad; }
template <int L> double wheel_ref(const WheelLegSim& s) { return s.hips[L].app->telemetry().wheel_ref_rad_s * s.wheel_radius_m; }
template <int L, int J> double link_ref(const WheelLegSim& s) { return s.joints[L][J].app->telemetry().theta_ref_rad; }

#define RIG_WHEEL_LEG_LEG_COLUMNS(L)                                                                                   \
  {"leg" #L "_steer", "rad", steer<L>}, {"leg" #L "_wheel", "m/s", wheel<L>}, {"leg" #L "_theta1", "rad", link<L, 0>}, \
      {"leg" #L "_theta2", "rad", link<L, 1>}, {"leg" #L "_steer_ref", "rad", steer_ref<L>},                             \
      {"leg" #L "_wheel_ref", "m/s", wheel_ref<L>}, {"leg" #L "_theta1_ref", "rad", link_ref<L, 0>},                    \
      {"leg" #L "_theta2_ref", "rad", link_ref<L, 1>}, {"leg" #L "_motor1", "rad", motor<L, 0>},                         \
      {"leg" #L "_motor2", "rad", motor<L, 1>}, {"leg" #L "_spring1", "rad", spring<L, 0>},                             \
      {"leg" #L "_spring2", "rad", spring<L, 1>}, {"leg" #L "_u1", "V", volts<L, 0>}, {"leg" #L "_u2", "V", volts<L, 1>}, \
      {"leg" #L "_i1", "A", amps<L, 0>}, {"leg" #L "_i2", "A", amps<L, 1>}, {"leg" #L "_u_hip", "V", hip_V<L>},          \
      {"leg" #L "_u_wheel", "V", wheel_V<L>}, {"leg" #L "_omni_N", "N", omni_N<L>},                                     \
      {"leg" #L "_board0", "1", hip_board<L>}, {"leg" #L "_board1", "1", board<L, 0>},                                  \
      {"leg" #L "_board2", "1", board<L, 1>}

double body_v(const WheelLegSim& s) { return std::cos(s.phys.theta_rad) * s.phys.vx_mps + std::sin(s.phys.theta_rad) * s.phys.vy_mps; }
double body_vn(const WheelLegSim& s) { return -std::sin(s.phys.theta_rad) * s.phys.vx_mps + std::cos(s.phys.theta_rad) * s.phys.vy_mps; }

// a column that logs one field of the simulation, of its physics state, posture or commanded twist
template <double WheelLegSim::*F>
double sim(const WheelLegSim& s) { return s.*F; }
template <double WheelLegState::*F>
double phys(const WheelLegSim& s) { return s.phys.*F; }
template <double WheelLegPosture::*F>
double pose(const WheelLegSim& s) { return s.posture.*F; }
template <double kin::Twist::*F>
double twist_ref(const WheelLegSim& s) { return s.twist_ref.*F; }

constexpr Column wheel_leg_columns[] = {
    {"x", "m", phys<&WheelLegState::x_m>},
    {"y", "m", phys<&WheelLegState::y_m>},
    {"theta", "rad", phys<&WheelLegState::theta_rad>},
    {"v", "m/s", body_v},
    {"vn", "m/s", body_vn},
    {"omega", "rad/s", phys<&WheelLegState::omega_rad_s>},
    {"z", "m", pose<&WheelLegPosture::z_m>},
    {"roll", "rad", pose<&WheelLegPosture::roll_rad>},
    {"pitch", "rad", pose<&WheelLegPosture::pitch_rad>},
    {"v_ref", "m/s", twist_ref<&kin::Twist::v>},
    {"vn_ref", "m/s", twist_ref<&kin::Twist::vn>},
    {"omega_ref", "rad/s", twist_ref<&kin::Twist::omega>},
    {"e_cross", "m", sim<&WheelLegSim::e_cross>},
    {"e_theta", "rad", sim<&WheelLegSim::e_theta>},
    {"track_phase", "1", sim<&WheelLegSim::phase>},
    RIG_WHEEL_LEG_LEG_COLUMNS(0),
    RIG_WHEEL_LEG_LEG_COLUMNS(1),
    RIG_WHEEL_LEG_LEG_COLUMNS(2),
    RIG_WHEEL_LEG_LEG_COLUMNS(3),
    {"electrical_J", "J", phys<&WheelLegState::electrical_J>},
    {"push_J", "J", phys<&WheelLegState::push_J>},
    {"copper_J", "J", phys<&WheelLegState::copper_J>},
    {"friction_J", "J", phys<&WheelLegState::friction_J>},
    {"damping_J", "J", phys<&WheelLegState::damping_J>},
    {"slip_J", "J", phys<&WheelLegState::slip_J>},
};
#undef RIG_WHEEL_LEG_LEG_COLUMNS

// the path a line or arc command follows, for the errors of the true pose against it
struct Path {
  WheelLegCommand::Kind kind = WheelLegCommand::Kind::twist;
  rigfw::PathLine<double> line;
  rigfw::PathArc<double> arc;
  [[nodiscard]] rigfw::PathError<double> error(double x, double y) const {
    return kind == WheelLegCommand::Kind::line ? rigfw::path_error(line, rigfw::Vec2<double>{x, y})
                                               : rigfw::path_error(arc, rigfw::Vec2<double>{x, y});
  }
};

// the robot as a plant of the generic loop
struct WheelLegLoop {
  using State = WheelLegSim;
  const WheelLegModel& m;
  const WheelLegPlant& plant;
  const WheelLegScenario& scenario;
  const WheelLegCommand& command;
  const Path& path;
  std::int64_t main_ticks, hip_ticks, joint_ticks, bus_ticks;

  void tick(State& s, std::int64_t k, double t) const {
    const auto now_ms = static_cast<std::uint32_t>(std::llround(t * 1e3));
    events(s, t);
    // the main board: the legs' states in, references onto the bus
    if (k % main_ticks == 0) main_board(s, k, t);
    while (!s.bus.empty() && s.bus.front().first <= k) {
      deliver(s, s.bus.front().second);
      s.bus.pop_front();
    }
    // the joint boards read their encoders and switches, and drive their motors
    for (int l = 0; l < legs; ++l)
      for (int j = 0; j < wheel_leg_joints; ++j) {
        JointBoard& b = s.joints[Leg(l)][Leg(j)];
        const SpringJointState& q = s.phys.joints[Leg(l)][Leg(j)];
        b.host.clock.now = now_ms;
        b.host.link_encoder.angle_rad = q.theta_j_rad;
        b.host.motor_encoder.angle_rad = q.theta_m_rad;
        // the reed switches just beyond the ends of the joint's range (or closed by the scenario)
        const double lo = (j == 0 ? m.kin.theta1_min_rad : m.kin.theta2_min_rad) - m.end_switch_margin_rad;
        const double hi = (j == 0 ? m.kin.theta1_max_rad : m.kin.theta2_max_rad) + m.end_switch_margin_rad;
        b.host.end_switches.closed = {s.switch_low[Leg(l)][Leg(j)] || q.theta_j_rad < lo, s.switch_high[Leg(l)][Leg(j)] || q.theta_j_rad > hi};
        if (k == 0) b.host.serial.send_line("start");
        b.app->tick(b.host.io);
        s.in.legs[Leg(l)].joint_V[Leg(j)] = righost::driver_voltage(b.host.motor, m.supply_V);
        s.in.legs[Leg(l)].joint_on[Leg(j)] = b.host.motor.enable;
      }
    // the hip/wheel boards read the hip's encoder and the wheel's counter
    for (int l = 0; l < legs; ++l) {
      HipBoard& b = s.hips[Leg(l)];
      b.host.clock.now = now_ms;
      b.host.hip_encoder.angle_rad = s.phys.hip_rad[Leg(l)];
      b.host.wheel_encoder.angle_rad = s.phys.wheel_rad[Leg(l)];
      b.app->tick(b.host.io);
      WheelLegInputs::Leg& in = s.in.legs[Leg(l)];
      in.hip_V = righost::driver_voltage(b.host.hip_motor, m.supply_V);
      in.wheel_V = righost::driver_voltage(b.host.wheel_motor, m.supply_V);
      in.hip_on = b.host.hip_motor.enable;
      in.wheel_on = b.host.wheel_motor.enable;
    }
    // what the log shows at this tick
    if (k % main_ticks == 0) {
      s.out = plant.outputs(s.phys, s.in);
      s.posture = plant.posture(s.phys);
    }
  }

  // pushes and outside torques acting now; switches and postures from their time on
  void events(State& s, double t) const {
    s.in.push_x_N = s.in.push_y_N = s.in.push_Nm = 0;
    for (auto& leg : s.in.joint_load_Nm) leg = {};
    for (const WheelLegEvent& e : scenario.events) {
      const bool on = t >= e.t_s - 1e-12 && t < e.t_s + e.duration_s - 1e-12;
      const Leg l = Leg(e.leg), j = Leg(e.joint - 1);
      switch (e.kind) {
        case WheelLegEvent::Kind::push:
          if (on) s.in.push_x_N += e.fx_N, s.in.push_y_N += e.fy_N, s.in.push_Nm += e.torque_Nm;
          break;
        case WheelLegEvent::Kind::joint_load:
          if (on) s.in.joint_load_Nm[l][j] += e.torque_Nm;
          break;
        case WheelLegEvent::Kind::end_switch:
          if (on) (e.high ? s.switch_high : s.switch_low)[l][j] = true;
          break;
        case WheelLegEvent::Kind::posture:
          if (on) s.height_m = e.height_m;
          break;
      }
    }
  }

  // one main-board period: its app on the boards' state messages and the true pose
  void main_board(State& s, std::int64_t k, double t) const {
    mainboard::App<double>& app = *s.main;
    rigfw::LegState<double> states[legs];
    for (int l = 0; l < legs; ++l) {
      const auto L = static_cast<std::uint8_t>(l);
      states[l].hip = s.hips[Leg(l)].app->state_message(L);
      for (int j = 0; j < wheel_leg_joints; ++j)
        states[l].joint[j] = s.joints[Leg(l)][Leg(j)].app->state_message(L, static_cast<std::uint8_t>(j + 1));
    }
    // the posture the main board holds (a scenario may change it)
    const auto posture = kin::posture_to_joints(m.kin, kin::Posture{s.height_m, 0, 0});
    double joint_rad[legs][2];
    for (int l = 0; l < legs; ++l) joint_rad[l][0] = posture[Leg(l)].theta1_rad, joint_rad[l][1] = posture[Leg(l)].theta2_rad;
    app.set_posture(joint_rad);
    if (command.kind == WheelLegCommand::Kind::twist) {
      const WheelLegTwistTable& table = *command.twists;
      if (t <= table.duration_s() + 1e-9) {
        const kin::Twist w = table.at(t);
        app.start_twist({w.v, w.vn, w.omega});
      } else {
        app.stop();
      }
    } else if (command.kind == WheelLegCommand::Kind::trajectory) {
      // the reference of this tick to the main board's pose tracker (rigfw/pose_tracker.hpp)
      double r[6];
      if (command.trajectory->at(t, r)) app.track_pose({{r[0], r[1], r[2]}, {r[3], r[4]}, r[5]});
      else app.stop();
    }
    const rigfw::PlanarPose<double> pose{s.phys.x_m, s.phys.y_m, s.phys.theta_rad};
    References refs;
    rigfw::LegReference<double> out[legs];
    app.tick(states, &pose, out);
    for (int l = 0; l < legs; ++l) refs[Leg(l)] = out[l];
    s.bus.emplace_back(k + bus_ticks, refs);
    account(s, k, t);
  }

  // the errors of the true pose: against the path, or against the commanded twist's pose
  void account(State& s, std::int64_t k, double t) const {
    const auto& tel = s.main->telemetry();
    if (command.kind == WheelLegCommand::Kind::trajectory) {
      // against the reference pose now, in its own frame
      double r[6];
      const bool on = command.trajectory->at(t, r);
      if (on) s.ref_pose = {r[0], r[1], r[2]};
      const double dx = s.phys.x_m - s.ref_pose.x_m, dy = s.phys.y_m - s.ref_pose.y_m, th = s.ref_pose.theta_rad;
      s.e_cross = -std::sin(th) * dx + std::cos(th) * dy;
      s.e_theta = wrap(th - s.phys.theta_rad);
      s.position_error = std::hypot(dx, dy);
      s.following = on && !tel.stopped_by_fault;
    } else if (command.kind == WheelLegCommand::Kind::twist) {
      if (k > 0) kin::integrate_twist(s.ref_pose, s.twist_ref, m.boards.main_period_s);
      const double dx = s.phys.x_m - s.ref_pose.x_m, dy = s.phys.y_m - s.ref_pose.y_m, th = s.ref_pose.theta_rad;
      s.e_cross = -std::sin(th) * dx + std::cos(th) * dy;
      s.e_theta = wrap(th - s.phys.theta_rad);
      s.position_error = std::hypot(dx, dy);
      s.following = t <= command.twists->duration_s() + 1e-9 && !tel.stopped_by_fault;
    } else {
      const rigfw::PathError<double> e = path.error(s.phys.x_m, s.phys.y_m);
      s.e_cross = e.e_cross_m;
      s.e_theta = rigfw::heading_error(e.heading_ref_rad, s.phys.theta_rad);
      s.position_error = std::abs(s.e_cross);
      s.following = tel.phase == rigfw::TrackPhase::following;
      if (tel.target_reached && !s.reached_s) {
        s.reached_s = t;
        const Eigen::Vector2d end = command.points.back();
        s.reached_distance_m = std::hypot(s.phys.x_m - end.x(), s.phys.y_m - end.y());
      }
    }
    s.twist_ref = {tel.twist_ref.v, tel.twist_ref.vn, tel.twist_ref.omega};
    s.phase = static_cast<double>(tel.phase);
    if (s.following) {
      s.sum_cross += s.position_error, s.sum_theta += std::abs(s.e_theta), ++s.samples;
      s.max_cross = std::max(s.max_cross, s.position_error);
      s.max_theta = std::max(s.max_theta, std::abs(s.e_theta));
    }
    if (tel.stopped_by_fault && s.faults.empty())
      s.faults.push_back({tel.fault_from.leg, tel.fault_from.joint, rigfw::fault_name(tel.fault), t});
  }

  // references arriving at the leg's boards
  void deliver(State& s, const References& refs) const {
    for (int l = 0; l < legs; ++l) {
      s.hips[Leg(l)].app->set_reference(refs[Leg(l)].hip);
      for (int j = 0; j < wheel_leg_joints; ++j) {
        const rigfw::JointReference<double>& r = refs[Leg(l)].joint[j];
        // hold keeps the joint where its last reference put it
        if (r.mode == rigfw::LegMode::run) s.joints[Leg(l)][Leg(j)].app->set_reference(r.theta_rad, r.omega_rad_s);
      }
    }
  }

  [[nodiscard]] std::string breach(const State& s) const {
    for (int l = 0; l < legs; ++l)
      for (int j = 0; j < wheel_leg_joints; ++j)
        if (std::abs(s.phys.joints[Leg(l)][Leg(j)].theta_j_rad) > std::numbers::pi)
          return fmt::format("leg {} joint {} turned past half a turn", l, j + 1);
    return {};
  }
  void step(State& s, double t0, double t1) const { plant.advance(s.phys, s.in, t1 - t0); }
  [[nodiscard]] bool finite(const State& s) const {
    return std::isfinite(s.phys.x_m) && std::isfinite(s.phys.y_m) && std::isfinite(s.phys.theta_rad) && std::isfinite(s.phys.vx_mps) &&
           std::isfinite(s.phys.electrical_J);
  }
  [[nodiscard]] std::span<const Column> columns() const { return wheel_leg_columns; }
};

} // namespace

double wheel_leg_nominal_time(const WheelLegTracker& t, double length_m, double slow_down_m) {
  // v(d) = v_end + (v_nom - v_end) d / zone over the zone, so dt = dd / v(d)
  const double zone = std::min(slow_down_m, length_m), vn = t.speed_mps, ve = t.end_speed_mps;
  const double slope = (vn - ve) / slow_down_m;
  const auto v = [&](double d) { return ve + slope * d; };
  const double stop = std::min(t.stop_tolerance_m, zone);
  const double in_zone = slope > 0 ? std::log(v(zone) / v(stop)) / slope : (zone - stop) / ve;
  return (length_m - zone) / vn + in_zone;
}

WheelLegTwistTable::WheelLegTwistTable(io::CsvReader& reader) {
  const std::size_t ct = reader.require("t"), cv = reader.require("v"), cn = reader.require("vn"), cw = reader.require("omega");
  reader.require_increasing(ct);
  while (reader.next()) {
    t_.push_back(reader[ct]);
    twist_.push_back({reader[cv], reader[cn], reader[cw]});
  }
  if (t_.empty()) fail_data("the twist table has no rows: expected at least one", Where{reader.name()});
  comments_ = reader.comments();
}

kin::Twist WheelLegTwistTable::at(double t_s) const {
  const double tr = t_.front() + t_s;
  if (tr <= t_.front()) return twist_.front();
  if (tr >= t_.back()) return twist_.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), tr) - t_.begin());
  const std::size_t lo = hi - 1;
  const double w = (tr - t_[lo]) / (t_[hi] - t_[lo]);
  const kin::Twist &a = twist_[lo], &b = twist_[hi];
  return {a.v + w * (b.v - a.v), a.vn + w * (b.vn - a.vn), a.omega + w * (b.omega - a.omega)};
}

WheelLegSummary run_wheel_leg(const WheelLegModel& m, const WheelLegScenario& scenario, const WheelLegSettings& settings,
                              const WheelLegCommand& command, std::ostream& out, const io::Provenance& provenance) {
  const LoopClock clock = loop_clock(m.boards.physics_step_s, m.boards.physics_step_s, "the physics step");
  const auto ticks = [&](double period) { return static_cast<std::int64_t>(std::llround(period / clock.period_s)); };
  const WheelLegPlant plant(m);
  Path path;
  path.kind = command.kind;
  double nominal_s = 0;
  const auto p = [&](std::size_t i) { return rigfw::Vec2<double>{command.points[i].x(), command.points[i].y()}; };
  if (command.kind == WheelLegCommand::Kind::line) {
    if (!rigfw::path_line(p(0), p(1), path.line)) fail_usage("--from and --to are the same point: expected a line of some length");
    nominal_s = wheel_leg_nominal_time(m.tracker, path.line.length_m, m.tracker.line_slow_down_m);
  } else if (command.kind == WheelLegCommand::Kind::arc) {
    if (!rigfw::path_arc(p(0), p(1), p(2), path.arc)) fail_usage("--through: the three points are on one line: expected an arc");
    nominal_s = wheel_leg_nominal_time(m.tracker, path.arc.radius_m * path.arc.sweep_rad, m.tracker.arc_slow_down_m);
  } else if (command.kind == WheelLegCommand::Kind::trajectory) {
    nominal_s = command.trajectory->duration_s();
  } else {
    nominal_s = command.twists->duration_s();
  }
  const WheelLegLoop loop{m, plant, scenario, command, path, ticks(m.boards.main_period_s), ticks(m.boards.hip_period_s),
                          ticks(m.boards.joint_period_s), ticks(m.boards.bus_latency_s)};

  // the robot at its start pose, standing in its stance, every board idle
  auto s = std::make_unique<WheelLegSim>();
  s->height_m = m.stance_height_m;
  s->wheel_radius_m = m.kin.wheel_radius_m;
  s->phys.x_m = settings.x0_m, s->phys.y_m = settings.y0_m, s->phys.theta_rad = settings.theta0_rad;
  s->ref_pose = {settings.x0_m, settings.y0_m, settings.theta0_rad};
  const auto stance = kin::posture_to_joints(m.kin, kin::Posture{m.stance_height_m, 0, 0});
  joint::Config<double> jc;
  const std::array<joint::Gains<double>, wheel_leg_joints> gains{wheel_leg_joint_gains(m, 0), wheel_leg_joint_gains(m, 1)};
  jc.period_us = static_cast<std::uint32_t>(std::llround(m.boards.joint_period_s * 1e6));
  jc.supply_V = m.supply_V;
  jc.spring_extension_max_rad = m.spring_extension_max_rad;
  const hip::Config<double> hc = hip_board_config<double>(m);
  for (int l = 0; l < legs; ++l) {
    for (int j = 0; j < wheel_leg_joints; ++j) {
      const double theta = j == 0 ? stance[Leg(l)].theta1_rad : stance[Leg(l)].theta2_rad;
      s->phys.joints[Leg(l)][Leg(j)] = {theta, theta, 0};
      JointBoard& b = s->joints[Leg(l)][Leg(j)];
      b.host.link_encoder.counts = b.host.motor_encoder.counts = m.encoder_counts;
      jc.gains = gains[Leg(j)];
      b.app.emplace(jc);
    }
    HipBoard& h = s->hips[Leg(l)];
    h.host.hip_encoder.counts = m.encoder_counts;
    h.host.wheel_encoder.counts_per_turn = m.boards.wheel_counts_per_turn;
    h.app.emplace(hc);
  }
  s->main.emplace(main_board_config<double>(m));
  s->main->set_pose({settings.x0_m, settings.y0_m, settings.theta0_rad});
  if (command.kind == WheelLegCommand::Kind::line) s->main->start_line(p(0), p(1));
  if (command.kind == WheelLegCommand::Kind::arc) s->main->start_arc(p(0), p(1), p(2));
  const double kinetic0 = plant.kinetic_J(s->phys), spring0 = plant.spring_J(s->phys);

  // a twist table and its hold, or a path's nominal time with room to be late
  const bool table = command.kind == WheelLegCommand::Kind::twist || command.kind == WheelLegCommand::Kind::trajectory;
  const double duration = table ? nominal_s + settings.hold_s : 1.5 * nominal_s + 2;
  const auto end_tick = static_cast<std::int64_t>(std::ceil(duration / clock.period_s - 1e-9));
  io::CsvWriter log(out, io::CsvWriter::Options{settings.precision, 32u << 20, false});
  log.comment(provenance.comment());
  if (command.twists) for (const auto& c : command.twists->comments()) log.comment(c);
  if (command.trajectory) for (const auto& c : command.trajectory->comments()) log.comment(c);
  run_loop(loop, *s, LoopPlan{clock, end_tick, static_cast<int>(loop.main_ticks)}, log);

  WheelLegSummary sum;
  sum.model = m.name;
  sum.scenario = scenario.name;
  constexpr const char* kinds[] = {"twist", "line", "arc", "trajectory"};
  sum.command = kinds[static_cast<int>(command.kind)];
  sum.duration_s = clock.tick_time_s(end_tick);
  sum.nominal_time_s = nominal_s;
  sum.time_to_target_s = s->reached_s;
  sum.target_distance_m = s->reached_distance_m;
  const double n = static_cast<double>(std::max<std::int64_t>(s->samples, 1));
  sum.mean_position_error_m = s->sum_cross / n, sum.max_position_error_m = s->max_cross;
  sum.mean_heading_error_rad = s->sum_theta / n, sum.max_heading_error_rad = s->max_theta;
  sum.final_x_m = s->phys.x_m, sum.final_y_m = s->phys.y_m, sum.final_theta_rad = s->phys.theta_rad;
  sum.electrical_J = s->phys.electrical_J, sum.push_J = s->phys.push_J, sum.copper_J = s->phys.copper_J;
  sum.friction_J = s->phys.friction_J, sum.damping_J = s->phys.damping_J, sum.slip_J = s->phys.slip_J;
  sum.kinetic_J = plant.kinetic_J(s->phys) - kinetic0;
  sum.spring_J = plant.spring_J(s->phys) - spring0;
  sum.faults = s->faults;
  sum.stopped_on_fault = s->main->telemetry().stopped_by_fault;
  for (auto& c : log_columns(loop.columns())) sum.columns.push_back({std::move(c.name), std::move(c.unit)});
  return sum;
}

} // namespace rig::sim
