// The spring joints' controllers come from lqi-gains: the eigenvalues of the simulator's joint
// loop, linearised numerically at rest without static friction, are the poles lqi-gains reports
// for the loop the board runs (board_loop_poles), to 1e-6.
//
// The loop is one spring joint of sim-run wheel-leg: the robot's plant (WheelLegPlant, RK4 at the
// model's physics step, the motor side quasi-static) with the joint board's app (joint::App on the
// host hal righost::JointHost, its gains those the simulator loads, wheel_leg_joint_gains), stepped
// as the simulator's joint stage steps it: every physics tick the host sets the encoders from the
// plant and ticks the app, whose control period runs every joint period, and the plant advances
// under the driver's voltage. (sim-run joint is the paper's unactuated spring rig: it has no board.)
//
// Linearised at rest with the joint motors' static friction Tq set to 0 in the model (the one
// switch, this test's: Tq's smooth sign law has an infinite slope at rest), by finite differences
// over one board period of every state: the plant's (theta_j, omega_j, theta_m) and the board's
// memory (the last link angle it read, for its backward difference, and its integrator). The
// encoders stay the 14-bit ones: a reading is exact at a whole count, so the angles the board
// reads are placed at whole counts and perturbed by whole counts, and quantization never enters a
// difference. The loop is then linear and the differences exact to rounding. What is left is the
// simulator's RK4 at 1 ms against the exact ZOH lqi-gains takes: about 1e-7 here (a global error
// of order h^4: with the physics step at the board's 5 ms it grows 5^4-fold, to 5e-5 and 2e-4).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numeric>
#include <optional>
#include <sstream>
#include <vector>

#include <Eigen/Dense>

#include "joint/joint_app.hpp"
#include "rig/control/commands.hpp"
#include "rig/control/design.hpp"
#include "rig/control/riccati.hpp"
#include "rig/io/json.hpp"
#include "rig/kin/posture.hpp"
#include "rig/sim/wheel_leg_model.hpp"
#include "rig/sim/wheel_leg_plant.hpp"
#include "righost/hip_host.hpp"
#include "righost/joint_host.hpp"
#include "sim/wheel_leg_joint_gains.hpp"

namespace {

using rig::sim::WheelLegModel;
using rig::sim::WheelLegPlant;
using Poles = Eigen::VectorXcd;

// what `lqi-gains design NAME` writes, read back
rig::control::Gains reported(const std::string& design) {
  std::istringstream in;
  std::ostringstream out, err;
  rig::control::DesignOptions o;
  o.document = design;
  REQUIRE(rig::control::lqi_gains_design(o, {in, out, err, {"lqi-gains", {"design", design}}}) == 0);
  return rig::control::read_gains(rig::io::parse_json(out.str(), "lqi-gains design " + design));
}

// the largest distance between two sets of eigenvalues of one size paired nearest to each other:
// of every pairing (permutation), the one whose largest distance is smallest
std::optional<double> paired_distance(const Poles& a, const Poles& b) {
  if (a.size() != b.size()) return std::nullopt;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(b.size()));
  std::iota(order.begin(), order.end(), 0);
  double best = HUGE_VAL;
  do {
    double worst = 0;
    for (Eigen::Index i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a(i) - b(order[static_cast<std::size_t>(i)])));
    best = std::min(best, worst);
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

// the loop's state: the plant's joint and the board's memory
enum : Eigen::Index { theta_j = 0, omega_j = 1, theta_m = 2, last_theta_j = 3, integral = 4, loop_states = 5 };
using LoopState = Eigen::Matrix<double, loop_states, 1>;

// one spring joint of leg 0 of the simulated robot, with its board
class JointLoop {
 public:
  JointLoop(const WheelLegModel& m, int joint, const joint::Gains<double>& gains) : m_(m), plant_(m), joint_(joint) {
    config_.gains = gains;
    config_.period_us = static_cast<std::uint32_t>(std::llround(m.boards.joint_period_s * 1e6));
    config_.supply_V = m.supply_V;
    config_.spring_extension_max_rad = m.spring_extension_max_rad;
    const auto stance = rig::kin::posture_to_joints(m.kin, rig::kin::Posture{m.stance_height_m, 0, 0});
    rest_counts_ = std::llround((joint == 0 ? stance[0].theta1_rad : stance[0].theta2_rad) / count_rad());
  }

  // the angle of a whole count from the rest angle, as the board computes it from that reading
  [[nodiscard]] double angle(std::int64_t counts_from_rest) const {
    return 6.283185307179586 * static_cast<double>(rest_counts_ + counts_from_rest) / static_cast<double>(m_.encoder_counts);
  }
  [[nodiscard]] double count_rad() const { return 6.283185307179586 / static_cast<double>(m_.encoder_counts); }
  [[nodiscard]] double rest() const { return angle(0); }

  // One board period from a state in which the plant's angles are `theta_j_counts`,
  // `theta_m_counts` from rest and its link rate `omega`, and the board last read the link
  // `last_counts` from rest with its integrator moved by `dz` from rest: the state as it was
  // (`from`, the board's memory as it holds it) and the state one period later.
  std::pair<LoopState, LoopState> period(std::int64_t theta_j_counts, double omega, std::int64_t theta_m_counts,
                                         std::int64_t last_counts, double dz) const {
    righost::JointHost<double> host;
    host.link_encoder.counts = host.motor_encoder.counts = m_.encoder_counts;
    joint::App<double> app(config_);
    const std::int64_t per = static_cast<std::int64_t>(std::llround(m_.boards.joint_period_s / m_.boards.physics_step_s));
    std::int64_t tick = 0;
    // a board tick at the simulator's clock with the encoders at these angles
    const auto board_tick = [&](double link, double motor) {
      host.clock.now = static_cast<std::uint32_t>(std::llround(static_cast<double>(tick) * m_.boards.physics_step_s * 1e3));
      host.link_encoder.angle_rad = link;
      host.motor_encoder.angle_rad = motor;
      app.tick(host.io);
      ++tick;
    };
    // started and settled at rest: two periods with the reference at the rest angle
    host.serial.send_line("start");
    for (int k = 0; k < 2 * per; ++k) {
      board_tick(rest(), rest());
      app.set_reference(rest(), 0);
    }
    REQUIRE(app.state() == rigfw::BoardState::running);
    // the board's memory placed by one period: the link read at `last_counts`, the integrator
    // moved by a reference away from rest for that period alone (z += T (theta_ref - theta_j))
    const double T = m_.boards.joint_period_s;
    app.set_reference(angle(last_counts) + dz / T, 0);
    for (int k = 0; k < per; ++k) board_tick(angle(last_counts), rest());
    REQUIRE(!app.telemetry().limited);
    app.set_reference(rest(), 0);

    // the plant there, every other joint and the body at rest, the drives off
    rig::sim::WheelLegState s;
    rig::sim::WheelLegInputs in;
    auto& q = s.joints[0][static_cast<std::size_t>(joint_)];
    q = {angle(theta_m_counts), angle(theta_j_counts), omega};
    const auto state = [&] {
      const auto& t = app.telemetry();
      return LoopState{q.theta_j_rad, q.omega_j_rad_s, q.theta_m_rad, t.theta_j_rad, t.integral_rad_s};
    };
    const LoopState from = state();
    // one board period as the simulator's joint stage and physics run it
    for (int k = 0; k < per; ++k) {
      board_tick(q.theta_j_rad, q.theta_m_rad);
      auto& leg = in.legs[0];
      leg.joint_V[static_cast<std::size_t>(joint_)] = righost::driver_voltage(host.motor, m_.supply_V);
      leg.joint_on[static_cast<std::size_t>(joint_)] = host.motor.enable;
      plant_.advance(s, in, m_.boards.physics_step_s);
    }
    REQUIRE(app.fault() == rigfw::LegFault::none);
    REQUIRE(!app.telemetry().limited);
    return {from, state()};
  }

  // the loop's matrix by finite differences about rest, each state moved on its own
  [[nodiscard]] Eigen::Matrix<double, loop_states, loop_states> linearised() const {
    const auto [x0, y0] = period(0, 0, 0, 0, 0);
    const std::pair<LoopState, LoopState> moved[loop_states] = {
        period(4, 0, 0, 0, 0), period(0, 0.1, 0, 0, 0), period(0, 0, 4, 0, 0), period(0, 0, 0, -4, 0), period(0, 0, 0, 0, 2e-5)};
    Eigen::Matrix<double, loop_states, loop_states> dx, dy;
    for (Eigen::Index i = 0; i < loop_states; ++i) {
      dx.col(i) = moved[i].first - x0;
      dy.col(i) = moved[i].second - y0;
    }
    return dy * dx.inverse();
  }

 private:
  const WheelLegModel& m_;
  WheelLegPlant plant_;
  int joint_;
  joint::Config<double> config_;
  std::int64_t rest_counts_ = 0;
};

// the robot's model without the joint motors' static friction
WheelLegModel frictionless_joints() {
  WheelLegModel m = rig::sim::load_wheel_leg_model("wheel-leg");
  m.joint1.Tq_Nm = m.joint2.Tq_Nm = 0;
  return m;
}

} // namespace

TEST_CASE("the simulator's spring-joint loops have the poles lqi-gains reports for the boards' loops, to 1e-6") {
  const WheelLegModel m = frictionless_joints();
  REQUIRE(m.boards.joint_designs[0] == "joint1-lqi");
  REQUIRE(m.boards.joint_designs[1] == "joint2-lqi");
  for (int j = 0; j < rig::sim::wheel_leg_joints; ++j) {
    CAPTURE(j + 1);
    const rig::control::Gains g = reported(m.boards.joint_designs[static_cast<std::size_t>(j)]);
    const JointLoop loop(m, j, rig::sim::wheel_leg_joint_gains(m, j));
    const Poles sim = rig::control::sorted_eigenvalues(loop.linearised());
    MESSAGE("joint ", j + 1, ": simulator ", sim.transpose(), "; reported ", g.board_loop_poles.transpose());
    // the board's loop as the simulator runs it
    const auto board = paired_distance(sim, g.board_loop_poles);
    REQUIRE(board);
    MESSAGE("joint ", j + 1, ": max |lambda_sim - lambda_reported| = ", *board);
    CHECK(*board <= 1e-6);
    // and not the design's A - B K, which the board does not run: it reads omega_j as a difference
    double farthest = 0;
    for (const std::complex<double>& p : g.solution.poles)
      farthest = std::max(farthest, (sim.array() - p).abs().minCoeff());
    MESSAGE("joint ", j + 1, ": a design pole lies ", farthest, " from the simulator's nearest eigenvalue");
    CHECK(farthest > 1e-3);
  }
}
