// The wheel-legged robot's boards emulated as a whole (rig/sim/wheel_leg_robot.hpp). Per physics
// step: the encoders and end switches from the plant, then the boards and buses in 10 us steps
// (each bus delivering the bytes its baud has sent, the main board's loop, every leg board's),
// then the drivers' voltages into the plant over the step, as sim-run wheel-leg does in-process.
#include "rig/sim/wheel_leg_robot.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "mainboard/main_board.hpp"
#include "rig/io/error.hpp"
#include "rig/kin/posture.hpp"
#include "rig/ota/image_file.hpp"
#include "rig/sim/wheel_leg_plant.hpp"
#include "righost/emulated_leg_boards.hpp"
#include "righost/half_duplex_bus.hpp"
#include "righost/host_io.hpp"
#include "wheel_leg_board_configs.hpp"
#include "wheel_leg_joint_gains.hpp"

namespace rig::sim {

namespace {

constexpr int legs = kin::leg_count;
constexpr std::uint32_t board_step_us = 10; // a byte's time at 1 Mbit/s
constexpr std::uint32_t quiet_wait_us = 500'000;

struct LegBoards {
  righost::HalfDuplexBus bus;
  righost::HalfDuplexBus::Port& master_line;
  righost::EmulatedHipBoard<float> hip;
  righost::EmulatedJointBoard<float> joint[2];
  LegBoards(std::uint32_t baud, std::uint8_t l)
      : bus(baud), master_line(bus.attach()), hip(bus.attach(), l), joint{{bus.attach(), l, 1}, {bus.attach(), l, 2}} {}
};

// a factory parameter of a board; one the description refuses is the model's fault
template <class Store, class Index>
void factory(Store& store, Index p, double value, const std::string& what) {
  if (store.assign(p, static_cast<float>(value)) != rigfw::Fault::none)
    fail_data(fmt::format("the model gives the boards' {} = {}, outside the limits of its parameter description", what, value),
              Where{"share/rig"});
}

} // namespace

struct WheelLegRobot::Impl {
  const WheelLegModel& m;
  WheelLegPlant plant;
  WheelLegState phys;
  WheelLegInputs in;
  std::vector<std::unique_ptr<LegBoards>> leg;
  righal::Serial* lines[legs] = {};
  std::unique_ptr<mainboard::MainBoard<float>> main;
  righost::Serial host_line;
  std::uint64_t now_us = 0;       // emulated time (the boards' 32-bit clocks wrap as on the robot)
  std::uint64_t last_host_us = 0; // when the host's last bytes came
  std::uint32_t step_us;

  Impl(const WheelLegModel& model, double x0, double y0, double th0)
      : m(model), plant(model), step_us(static_cast<std::uint32_t>(std::llround(model.boards.physics_step_s * 1e6))) {
    // the boards and buses run every 10 us: a physics step must be a whole number of them
    if (step_us % board_step_us != 0 || std::abs(step_us * 1e-6 - model.boards.physics_step_s) > 1e-12)
      fail_data(fmt::format("boards.physics_step_s is {} s: the emulated boards (--serve) expected a whole number of 10 us steps",
                            model.boards.physics_step_s),
                Where{model.name});
    const auto baud = static_cast<std::uint32_t>(m.boards.leg_bus_baud);
    const auto stance = kin::posture_to_joints(m.kin, kin::Posture{m.stance_height_m, 0, 0});
    const joint::Gains<double> gains[2] = {wheel_leg_joint_gains(m, 0), wheel_leg_joint_gains(m, 1)};
    const hip::Config<double> hc = hip_board_config<double>(m);
    phys.x_m = x0, phys.y_m = y0, phys.theta_rad = th0;
    for (std::uint8_t l = 0; l < legs; ++l) {
      leg.push_back(std::make_unique<LegBoards>(baud, l));
      LegBoards& b = *leg.back();
      lines[l] = &b.master_line;
      for (int j = 0; j < 2; ++j) {
        const double theta = j == 0 ? stance[l].theta1_rad : stance[l].theta2_rad;
        phys.joints[l][std::size_t(j)] = {theta, theta, 0};
        auto& jb = b.joint[j];
        jb.host.link_encoder.counts = jb.host.motor_encoder.counts = m.encoder_counts;
        const joint::Gains<double>& g = gains[j];
        factory(jb.params, joint::Param::k_theta_j, g.K_state[0], "joint gain k_theta_j");
        factory(jb.params, joint::Param::k_omega_j, g.K_state[1], "joint gain k_omega_j");
        factory(jb.params, joint::Param::k_theta_m, g.K_state[2], "joint gain k_theta_m");
        factory(jb.params, joint::Param::k_integral, g.K_integral, "joint gain k_integral");
        factory(jb.params, joint::Param::spring_extension_max, m.spring_extension_max_rad, "spring_extension_max");
        factory(jb.params, joint::Param::supply_V, m.supply_V, "supply_V");
        jb.boot(static_cast<std::uint16_t>(0x100u + 16u * l + unsigned(j)));
      }
      auto& h = b.hip;
      h.host.hip_encoder.counts = m.encoder_counts;
      h.host.wheel_encoder.counts_per_turn = m.boards.wheel_counts_per_turn;
      factory(h.params, hip::Param::kp, hc.hip_pid.kp, "hip kp");
      factory(h.params, hip::Param::kd, hc.hip_pid.kd, "hip kd");
      factory(h.params, hip::Param::kd_filter_s, hc.hip_pid.derivative_filter_s, "hip kd_filter_s");
      factory(h.params, hip::Param::hip_rate_max, hc.hip_rate_max_rad_s, "hip_rate_max");
      factory(h.params, hip::Param::hip_limit, hc.hip_limit_rad, "hip_limit");
      factory(h.params, hip::Param::wheel_kp, hc.wheel_pid.kp, "wheel_kp");
      factory(h.params, hip::Param::wheel_ki, hc.wheel_pid.ki, "wheel_ki");
      factory(h.params, hip::Param::wheel_feedforward, hc.wheel_feedforward_V_s, "wheel_feedforward");
      factory(h.params, hip::Param::wheel_counts_per_turn, hc.wheel_counts_per_turn, "wheel_counts_per_turn");
      factory(h.params, hip::Param::supply_V, m.supply_V, "supply_V");
      h.boot(static_cast<std::uint16_t>(0x200u + l));
    }
    main = std::make_unique<mainboard::MainBoard<float>>(main_board_config<float>(m), mainboard::MainBoardConfig{{baud}},
                                                         0x0A01, rigfw::OtaVersion{1, 0, 0});
    main->app().set_pose({float(x0), float(y0), float(th0)});
    float posture[legs][2];
    for (int l = 0; l < legs; ++l) posture[l][0] = float(stance[std::size_t(l)].theta1_rad), posture[l][1] = float(stance[std::size_t(l)].theta2_rad);
    main->app().set_posture(posture);
    main->start(host_line);
  }

  // the sensors from the plant at the start of a physics step
  void sense() {
    for (int l = 0; l < legs; ++l) {
      LegBoards& b = *leg[std::size_t(l)];
      for (int j = 0; j < 2; ++j) {
        auto& host = b.joint[j].host;
        const SpringJointState& q = phys.joints[std::size_t(l)][std::size_t(j)];
        host.link_encoder.angle_rad = q.theta_j_rad;
        host.motor_encoder.angle_rad = q.theta_m_rad;
        // the reed switches just beyond the ends of the joint's range
        const double lo = (j == 0 ? m.kin.theta1_min_rad : m.kin.theta2_min_rad) - m.end_switch_margin_rad;
        const double hi = (j == 0 ? m.kin.theta1_max_rad : m.kin.theta2_max_rad) + m.end_switch_margin_rad;
        host.end_switches.closed = {q.theta_j_rad < lo, q.theta_j_rad > hi};
      }
      b.hip.host.hip_encoder.angle_rad = phys.hip_rad[std::size_t(l)];
      b.hip.host.wheel_encoder.angle_rad = phys.wheel_rad[std::size_t(l)];
    }
  }

  // the drivers' voltages, held over the physics step
  void actuate() {
    const auto supply = static_cast<float>(m.supply_V);
    for (int l = 0; l < legs; ++l) {
      LegBoards& b = *leg[std::size_t(l)];
      WheelLegInputs::Leg& u = in.legs[std::size_t(l)];
      for (int j = 0; j < 2; ++j) {
        u.joint_V[std::size_t(j)] = righost::driver_voltage(b.joint[j].host.motor, supply);
        u.joint_on[std::size_t(j)] = b.joint[j].host.motor.enable;
      }
      u.hip_V = righost::driver_voltage(b.hip.host.hip_motor, supply);
      u.wheel_V = righost::driver_voltage(b.hip.host.wheel_motor, supply);
      u.hip_on = b.hip.host.hip_motor.enable;
      u.wheel_on = b.hip.host.wheel_motor.enable;
    }
  }

  void step() {
    sense();
    for (std::uint32_t k = 0; k < step_us / board_step_us; ++k, now_us += board_step_us) {
      if (!host_line.incoming.empty()) last_host_us = now_us;
      const auto clock = static_cast<std::uint32_t>(now_us); // a board's microsecond clock
      for (auto& b : leg) b->bus.advance(now_us);
      main->poll(clock, host_line, lines);
      for (auto& b : leg) {
        b->hip.run(clock);
        b->joint[0].run(clock);
        b->joint[1].run(clock);
      }
    }
    actuate();
    plant.advance(phys, in, m.boards.physics_step_s);
  }
};

WheelLegRobot::WheelLegRobot(const WheelLegModel& m, double x0_m, double y0_m, double theta0_rad)
    : impl_(std::make_unique<Impl>(m, x0_m, y0_m, theta0_rad)) {}
WheelLegRobot::~WheelLegRobot() = default;

void WheelLegRobot::step() { impl_->step(); }
double WheelLegRobot::time_s() const { return static_cast<double>(impl_->now_us) / 1e6; }
double WheelLegRobot::step_s() const { return impl_->step_us * 1e-6; }

void WheelLegRobot::from_host(std::string_view bytes) { impl_->host_line.incoming.insert(impl_->host_line.incoming.end(), bytes.begin(), bytes.end()); }

std::string WheelLegRobot::to_host() {
  std::string out;
  out.swap(impl_->host_line.sent);
  return out;
}

void WheelLegRobot::fail_self_test_of(const std::vector<std::string>& versions) {
  std::vector<rigfw::OtaVersion> failing;
  for (const std::string& v : versions) failing.push_back(ota::parse_version(v, "--self-test-fails"));
  const auto fails = [failing](const rigfw::OtaVersion& v) { return std::find(failing.begin(), failing.end(), v) != failing.end(); };
  for (auto& b : impl_->leg) {
    b->hip.self_test_fails = fails;
    for (auto& j : b->joint) j.self_test_fails = fails;
  }
}

bool WheelLegRobot::waits_for_host() const {
  const Impl& r = *impl_;
  if (!r.host_line.incoming.empty()) return false;
  // a leg board busy on its own changes what the host will be told
  const auto clock = static_cast<std::uint32_t>(r.now_us);
  const auto busy = [clock](const righost::EmulatedLegBoardCore& b) {
    return b.stalled(clock) || b.ota->self_test().state() == rigfw::SelfTestState::running || b.fetching();
  };
  for (const auto& b : r.leg)
    if (busy(b->hip) || busy(b->joint[0]) || busy(b->joint[1])) return false;
  if (r.main->stream().starved(r.main->next_tick_us())) return true;
  return r.main->app().telemetry().drive == mainboard::Drive::stop && r.now_us - r.last_host_us >= quiet_wait_us;
}

namespace {
// the log's columns after t (the names of sim-run wheel-leg's log)
constexpr const char* body_columns[][2] = {{"x", "m"},      {"y", "m"},          {"theta", "rad"},     {"v", "m/s"},
                                           {"vn", "m/s"},   {"omega", "rad/s"},  {"v_ref", "m/s"},     {"vn_ref", "m/s"},
                                           {"omega_ref", "rad/s"}, {"drive", "1"}};
constexpr const char* leg_columns[][2] = {{"steer", "rad"}, {"wheel", "m/s"},  {"theta1", "rad"}, {"theta2", "rad"},
                                          {"board0", "1"},  {"board1", "1"}, {"board2", "1"}};
} // namespace

std::vector<ColumnName> WheelLegRobot::columns() const {
  std::vector<ColumnName> c{{"t", "s"}};
  for (const auto& b : body_columns) c.push_back({b[0], b[1]});
  for (int l = 0; l < legs; ++l)
    for (const auto& b : leg_columns) c.push_back({fmt::format("leg{}_{}", l, b[0]), b[1]});
  return c;
}

void WheelLegRobot::row(std::vector<double>& v) const {
  const Impl& r = *impl_;
  const WheelLegState& s = r.phys;
  const WheelLegOutputs out = r.plant.outputs(s, r.in);
  const auto& tel = r.main->app().telemetry();
  const double c = std::cos(s.theta_rad), sn = std::sin(s.theta_rad);
  v = {time_s(), s.x_m, s.y_m, s.theta_rad, c * s.vx_mps + sn * s.vy_mps, -sn * s.vx_mps + c * s.vy_mps, s.omega_rad_s,
       tel.twist_ref.v, tel.twist_ref.vn, tel.twist_ref.omega, static_cast<double>(tel.drive)};
  for (int l = 0; l < legs; ++l) {
    const LegBoards& b = *r.leg[std::size_t(l)];
    v.insert(v.end(), {s.hip_rad[std::size_t(l)], out.legs[std::size_t(l)].rim_mps, s.joints[std::size_t(l)][0].theta_j_rad,
                       s.joints[std::size_t(l)][1].theta_j_rad, static_cast<double>(b.hip.app->state()),
                       static_cast<double>(b.joint[0].app->state()), static_cast<double>(b.joint[1].app->state())});
  }
}

double WheelLegRobot::x_m() const { return impl_->phys.x_m; }
double WheelLegRobot::y_m() const { return impl_->phys.y_m; }
double WheelLegRobot::theta_rad() const { return impl_->phys.theta_rad; }

WheelLegRobotCounts WheelLegRobot::counts() const {
  const Impl& r = *impl_;
  WheelLegRobotCounts c;
  const mainboard::HostLineCounts& h = r.main->counts();
  c.host_frames = h.frames, c.bad_host_frames = h.bad_frames, c.routed = h.routed, c.watchdog_stops = h.watchdog_stops;
  c.stream_late_rows = r.main->stream().late();
  for (int l = 0; l < legs; ++l)
    c.bus_utilization[l] = r.now_us > 0 ? static_cast<double>(r.leg[std::size_t(l)]->bus.busy_ns()) / (static_cast<double>(r.now_us) * 1e3) : 0;
  return c;
}

} // namespace rig::sim
