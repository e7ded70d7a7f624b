// The wheel-legged robot's physics (wheel_leg_plant.hpp): the drives' quasi-static speeds found
// as roots of their torque balances, the contact forces from those, then the body's and the
// links' accelerations; RK4 over the state and the energy books together.
#include "rig/sim/wheel_leg_plant.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <tuple>
#include <utility>

#include <Eigen/Dense>

namespace rig::sim {

namespace {

// every field of a state, with the same field of the others
template <class F, class A, class... B>
void each_field(F f, A& a, B&... b) {
  f(a.x_m, b.x_m...), f(a.y_m, b.y_m...), f(a.theta_rad, b.theta_rad...);
  f(a.vx_mps, b.vx_mps...), f(a.vy_mps, b.vy_mps...), f(a.omega_rad_s, b.omega_rad_s...);
  for (std::size_t L = 0; L < kin::leg_count; ++L) {
    f(a.hip_rad[L], b.hip_rad[L]...);
    f(a.wheel_rad[L], b.wheel_rad[L]...);
    for (std::size_t J = 0; J < wheel_leg_joints; ++J) {
      f(a.joints[L][J].theta_m_rad, b.joints[L][J].theta_m_rad...);
      f(a.joints[L][J].theta_j_rad, b.joints[L][J].theta_j_rad...);
      f(a.joints[L][J].omega_j_rad_s, b.joints[L][J].omega_j_rad_s...);
    }
  }
  f(a.electrical_J, b.electrical_J...), f(a.push_J, b.push_J...), f(a.copper_J, b.copper_J...);
  f(a.friction_J, b.friction_J...), f(a.damping_J, b.damping_J...), f(a.slip_J, b.slip_J...);
}

// y = x + a d, field by field; the drives' speeds as the rates d found them
WheelLegState plus(const WheelLegState& x, double a, const WheelLegState& d) {
  WheelLegState y = x;
  each_field([a](double& yi, const double& di) { yi += a * di; }, y, d);
  y.drive_speed = d.drive_speed;
  return y;
}

// a DC drive at output speed w under u (eqs. (1)-(2)): its current, and the power it draws, loses
// in copper and loses to friction
struct DriveAt {
  double current_A, electrical_W, copper_W, friction_W;
};

DriveAt drive_at(const DcDrive& d, double R, double w_s, double u_V, bool on, double w) {
  DriveAt a;
  // static friction made smooth: Tq w / sqrt(w^2 + w_s^2)
  const double q = 1 / std::sqrt(w * w + w_s * w_s), th = w * q;
  a.current_A = on ? (u_V - d.k_Nm_per_A * w) / R : 0.0;
  a.electrical_W = u_V * a.current_A;
  a.copper_W = R * a.current_A * a.current_A;
  a.friction_W = (d.Tq_Nm * th + d.Bv_Nms * w) * w;
  return a;
}

// a drive's output torque as a function of its speed alone, for the root searches:
// a - b w - Tq w / sqrt(w^2 + w_s^2) - Bv w, and its slope
struct TorqueCurve {
  double a, b, Tq, ws2, Bv;
  TorqueCurve() = default;
  TorqueCurve(const DcDrive& d, double R, double w_s, double u_V, bool on)
      : a(on ? d.k_Nm_per_A * u_V / R : 0.0), b(on ? d.k_Nm_per_A * d.k_Nm_per_A / R : 0.0), Tq(d.Tq_Nm), ws2(w_s * w_s), Bv(d.Bv_Nms) {}
  [[nodiscard]] std::pair<double, double> at(double w) const {
    const double q = 1 / std::sqrt(w * w + ws2);
    return {a - (b + Bv) * w - Tq * w * q, -b - Bv - Tq * ws2 * q * q * q};
  }
};

// the roots of those of N decreasing functions (each a Root with balance(w): value and slope)
// that `open` marks, each from its start in w, into w: Newton's steps, each kept inside the
// bracket that the signs found so far give (bisection where a step would leave it), to 1e-12 of
// the speed. The searches are independent: each pass takes one step of every unfinished one, so
// that their chains of square roots and divisions overlap in the processor instead of waiting on
// each other; each takes the steps it would take alone.
template <class Root, std::size_t N>
void decreasing_roots(const std::array<Root, N>& g, std::array<double, N>& w, std::array<bool, N> open) {
  std::array<double, N> lo, hi;
  lo.fill(-HUGE_VAL);
  hi.fill(HUGE_VAL);
  std::size_t left = 0;
  for (const bool o : open) left += o ? 1 : 0;
  for (int i = 0; i < 100 && left > 0; ++i)
    for (std::size_t n = 0; n < N; ++n) {
      if (!open[n]) continue;
      const auto [v, dv] = g[n].balance(w[n]);
      if (v > 0) lo[n] = w[n];
      else if (v < 0) hi[n] = w[n];
      else {
        open[n] = false, --left;
        continue;
      }
      double next = w[n] - v / dv; // dv < 0: the step goes the way the sign says
      // a step under the tolerance is the root, also where it rounds onto the end of the bracket
      if (std::abs(next - w[n]) <= 1e-12 * (1 + std::abs(w[n]))) {
        open[n] = false, --left;
        w[n] = next;
        continue;
      }
      // outside the bracket: halve it, or while it is open on that side, reach further out
      if (!(next > lo[n] && next < hi[n]))
        next = std::isfinite(lo[n]) && std::isfinite(hi[n]) ? 0.5 * (lo[n] + hi[n])
               : v > 0                                      ? w[n] + 1 + std::abs(w[n])
                                                            : w[n] - 1 - std::abs(w[n]);
      if (std::abs(next - w[n]) <= 1e-12 * (1 + std::abs(w[n]))) open[n] = false, --left;
      w[n] = next;
    }
}

// the rubber wheel's drive against its contact force's moment r F (F along the wheel's heading,
// the slip v_along - r w with the cross slip in across2 = v_across^2 + s0^2)
struct WheelBalance {
  TorqueCurve curve;
  double mu_n, v_along, across2, r;
  [[nodiscard]] std::pair<double, double> balance(double w) const {
    const auto [torque, slope] = curve.at(w);
    const double sl = v_along - r * w, inv = 1 / std::sqrt(sl * sl + across2);
    const double f_along = -mu_n * sl * inv; // the ground's force on the wheel, along its heading
    const double df = mu_n * r * across2 * inv * inv * inv;
    return {torque - r * f_along, slope - r * df};
  }
};

// the hip's drive against its rubber wheel's scrub as the wheel turns on the ground (scrub
// radius a_p, the body turning at omega)
struct HipBalance {
  TorqueCurve curve;
  double mu_n, omega, a_p, s0;
  [[nodiscard]] std::pair<double, double> balance(double w) const {
    const auto [torque, slope] = curve.at(w);
    const double edge = a_p * (omega + w), q = 1 / std::sqrt(edge * edge + s0 * s0);
    return {torque - mu_n * a_p * edge * q, slope - mu_n * a_p * a_p * s0 * s0 * q * q * q};
  }
};

// a spring joint's motor against the spring and damper it drives (the link at omega_j)
struct JointBalance {
  TorqueCurve curve;
  double spring, B, omega_j;
  [[nodiscard]] std::pair<double, double> balance(double w) const {
    const auto [torque, slope] = curve.at(w);
    return {torque - spring - B * (w - omega_j), slope - B};
  }
};

// the magnitude mu N s / sqrt(s^2 + s0^2) of a smooth friction force against slip s
double smooth_friction(double mu_N, double s, double s0) { return mu_N * s / std::sqrt(s * s + s0 * s0); }

} // namespace

WheelLegPlant::WheelLegPlant(const WheelLegModel& m) : m_(m) {
  // nothing solved yet: a NaN equals nothing
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  for (Solved& v : hip_solved_) v = {{none, none, none, none, none}, 0, 0, 0, 0, 0, 0};
  for (Solved& v : joint_solved_) v = {{none, none, none, none, none}, 0, 0, 0, 0, 0, 0};
  for (OmniShare& v : omni_solved_) v = {none, none, 0};
  for (HipAngle& v : hip_angle_) v = {none, 0, 0};
}

double WheelLegPlant::omni_share(const std::array<SpringJointState, wheel_leg_joints>& leg) const {
  // link 2's inclination alpha = theta1 + theta2: as the knee bends (alpha < 0) the omni wheel,
  // behind and above the rubber one on that link, comes down to it (the SimTwo model's layout)
  const double alpha = leg[0].theta_j_rad + leg[1].theta_j_rad;
  const double rise_m = m_.omni_above_m * std::cos(alpha) + m_.omni_behind_m * std::sin(alpha);
  // the smooth maximum's weight of the lower wheel: 1 / (1 + exp(rise / depth))
  return 1.0 / (1.0 + std::exp(rise_m / m_.share_depth_m));
}

WheelLegPosture WheelLegPlant::posture(const WheelLegState& s) const {
  const kin::Model& k = m_.kin;
  Eigen::Matrix<double, kin::leg_count, 3> a;
  Eigen::Matrix<double, kin::leg_count, 1> h;
  for (int l = 0; l < kin::leg_count; ++l) {
    const auto L = static_cast<std::size_t>(l);
    const auto& q = s.joints[L];
    const double t1 = q[0].theta_j_rad, alpha = t1 + q[1].theta_j_rad;
    const double axle = k.joint1_below_hip_m + k.link1_m * std::cos(t1) + k.link2_m * std::cos(alpha);
    const double w = omni_share(q);
    const double rise = m_.omni_above_m * std::cos(alpha) + m_.omni_behind_m * std::sin(alpha);
    // the hip's height over the ground: on the rubber wheel, or on the omni wheel risen by `rise`
    h(l) = (1 - w) * axle + w * (axle - rise) + k.wheel_radius_m;
    a.row(l) << 1.0, k.p_leg_body[L].x(), k.p_leg_body[L].y();
  }
  // the plane through the four hips: z = z0 + c_x x + c_y y, so pitch = -c_x, roll = c_y
  const Eigen::Vector3d c = (a.transpose() * a).ldlt().solve(a.transpose() * h);
  return {c(0), std::atan(c(2)), std::atan(-c(1))};
}

void WheelLegPlant::rates(const WheelLegState& s, const WheelLegInputs& u, WheelLegState& d, WheelLegOutputs* out) const {
  constexpr std::size_t legs = kin::leg_count, joints = legs * wheel_leg_joints;
  const kin::Model& k = m_.kin;
  const double R = m_.R_ohm, ws = m_.friction_speed_rad_s, s0 = m_.slip_speed_mps, r = k.wheel_radius_m;
  const double a_p = m_.scrub_radius_m, K = m_.spring_K_Nm_per_rad, B = m_.spring_B_Nms_per_rad;
  // every rate is set below, the energy books summed from zero
  d.electrical_J = d.copper_J = d.friction_J = d.damping_J = d.slip_J = 0;
  d.x_m = s.vx_mps;
  d.y_m = s.vy_mps;
  d.theta_rad = s.omega_rad_s;
  const double c = std::cos(s.theta_rad), sn = std::sin(s.theta_rad);
  double fx = u.push_x_N, fy = u.push_y_N, tz = u.push_Nm;
  d.push_J = u.push_x_N * s.vx_mps + u.push_y_N * s.vy_mps + u.push_Nm * s.omega_rad_s;

  // each leg's contact: the hip point in the world and its velocity (section 2.5), along and
  // across the wheel's heading psi = theta + theta0 (its cosine and sine by the sum of the two
  // angles'), and the leg's weight on its two wheels
  struct Contact {
    double px, py, ex, ey, v_along, v_across, n_rubber, n_omni;
  };
  std::array<Contact, legs> at;
  // every drive's torque balance (the rubber wheels', the hips', the spring joints' motors; a
  // hip's or joint's only where it must search, the others are as last solved) and where each
  // search starts
  std::array<WheelBalance, legs> wheel_g;
  std::array<HipBalance, legs> hip_g;
  std::array<JointBalance, joints> joint_g;
  std::array<double, legs> w_wheels, w_hips;
  std::array<double, joints> w_motors, springs;
  std::array<bool, legs> search_hip;
  std::array<bool, joints> search_joint;
  for (std::size_t L = 0; L < legs; ++L) {
    const WheelLegInputs::Leg& in = u.legs[L];
    Contact& a = at[L];
    a.px = c * k.p_leg_body[L].x() - sn * k.p_leg_body[L].y();
    a.py = sn * k.p_leg_body[L].x() + c * k.p_leg_body[L].y();
    const double vcx = s.vx_mps - s.omega_rad_s * a.py, vcy = s.vy_mps + s.omega_rad_s * a.px;
    HipAngle& hip_angle = hip_angle_[L];
    if (!(hip_angle.rad == s.hip_rad[L])) hip_angle = {s.hip_rad[L], std::cos(s.hip_rad[L]), std::sin(s.hip_rad[L])};
    a.ex = c * hip_angle.cos - sn * hip_angle.sin, a.ey = sn * hip_angle.cos + c * hip_angle.sin;
    a.v_along = vcx * a.ex + vcy * a.ey, a.v_across = -vcx * a.ey + vcy * a.ex;
    OmniShare& omni = omni_solved_[L];
    const double theta1 = s.joints[L][0].theta_j_rad, theta2 = s.joints[L][1].theta_j_rad;
    if (!(omni.theta1_rad == theta1 && omni.theta2_rad == theta2)) omni = {theta1, theta2, omni_share(s.joints[L])};
    const double w_omni = omni.share;
    a.n_rubber = (1 - w_omni) * m_.leg_load_N[L], a.n_omni = w_omni * m_.leg_load_N[L];
    const double mu_n = m_.rubber_mu * a.n_rubber;
    wheel_g[L] = {TorqueCurve(m_.wheel, R, ws, in.wheel_V, in.wheel_on), mu_n, a.v_along, a.v_across * a.v_across + s0 * s0, r};
    w_wheels[L] = s.drive_speed[L][0];
    const std::array<double, 5> hip_from{in.hip_V, in.hip_on ? 1.0 : 0.0, mu_n, s.omega_rad_s, s.drive_speed[L][1]};
    search_hip[L] = hip_solved_[L].from != hip_from;
    if (search_hip[L]) hip_g[L] = {TorqueCurve(m_.hip, R, ws, in.hip_V, in.hip_on), mu_n, s.omega_rad_s, a_p, s0};
    w_hips[L] = search_hip[L] ? s.drive_speed[L][1] : hip_solved_[L].w;
    for (std::size_t J = 0; J < wheel_leg_joints; ++J) {
      const std::size_t n = L * wheel_leg_joints + J;
      const SpringJointState& q = s.joints[L][J];
      const double spring = springs[n] = K * (q.theta_m_rad - q.theta_j_rad);
      const std::array<double, 5> joint_from{in.joint_V[J], in.joint_on[J] ? 1.0 : 0.0, spring, q.omega_j_rad_s, s.drive_speed[L][2 + J]};
      search_joint[n] = joint_solved_[n].from != joint_from;
      if (search_joint[n]) joint_g[n] = {TorqueCurve(J == 0 ? m_.joint1 : m_.joint2, R, ws, in.joint_V[J], in.joint_on[J]), spring, B, q.omega_j_rad_s};
      w_motors[n] = search_joint[n] ? s.drive_speed[L][2 + J] : joint_solved_[n].w;
    }
  }
  // the drives' quasi-static speeds: the roots of their balances, from the last ones found
  decreasing_roots(wheel_g, w_wheels, std::array<bool, legs>{true, true, true, true});
  decreasing_roots(hip_g, w_hips, search_hip);
  decreasing_roots(joint_g, w_motors, search_joint);

  for (std::size_t L = 0; L < legs; ++L) {
    const WheelLegInputs::Leg& in = u.legs[L];
    const Contact& a = at[L];
    const double mu_n = wheel_g[L].mu_n;
    // the rubber wheel's contact force at its speed
    const double w_wheel = w_wheels[L];
    d.wheel_rad[L] = w_wheel;
    d.drive_speed[L][0] = w_wheel;
    const DriveAt wheel = drive_at(m_.wheel, R, ws, in.wheel_V, in.wheel_on, w_wheel);
    const double slip_along = a.v_along - r * w_wheel;
    const double dd = std::sqrt(slip_along * slip_along + a.v_across * a.v_across + s0 * s0);
    double f_along = -mu_n * slip_along / dd, f_across = -mu_n * a.v_across / dd;
    double slip_W = mu_n * (slip_along * slip_along + a.v_across * a.v_across) / dd;
    // the omni wheel: rolling resistance forward, its rollers' low friction sideways
    const double fo_along = -smooth_friction(m_.omni_rolling_mu * a.n_omni, a.v_along, s0);
    const double fo_across = -smooth_friction(m_.omni_lateral_mu * a.n_omni, a.v_across, s0);
    slip_W -= fo_along * a.v_along + fo_across * a.v_across;
    f_along += fo_along;
    f_across += fo_across;

    // the hip's power and scrub at its speed
    Solved& hip = hip_solved_[L];
    const double w_hip = w_hips[L];
    if (search_hip[L]) {
      const DriveAt p = drive_at(m_.hip, R, ws, in.hip_V, in.hip_on, w_hip);
      const double edge = a_p * (s.omega_rad_s + w_hip);
      const double scrub_Nm = a_p > 0 ? -mu_n * a_p * edge / std::sqrt(edge * edge + s0 * s0) : 0.0;
      hip = {{in.hip_V, in.hip_on ? 1.0 : 0.0, mu_n, s.omega_rad_s, s.drive_speed[L][1]},
             w_hip, p.current_A, p.electrical_W, p.copper_W, p.friction_W, scrub_Nm};
    }
    slip_W -= hip.scrub_Nm * (s.omega_rad_s + w_hip);
    d.hip_rad[L] = w_hip;
    d.drive_speed[L][1] = w_hip;

    // the ground's force on the body, at the hip point, and its moment; the scrub's reaction
    const double gx = f_along * a.ex - f_across * a.ey, gy = f_along * a.ey + f_across * a.ex;
    fx += gx;
    fy += gy;
    tz += a.px * gy - a.py * gx + hip.scrub_Nm;

    d.electrical_J += wheel.electrical_W + hip.electrical_W;
    d.copper_J += wheel.copper_W + hip.copper_W;
    d.friction_J += wheel.friction_W + hip.friction_W;
    d.slip_J += slip_W;

    // the spring joints: the motor side at its speed drives the spring, the damper and the link
    for (std::size_t J = 0; J < wheel_leg_joints; ++J) {
      const std::size_t n = L * wheel_leg_joints + J;
      const SpringJointState& q = s.joints[L][J];
      const double spring = springs[n];
      const double w_m = w_motors[n];
      Solved& motor = joint_solved_[n];
      if (search_joint[n]) {
        const DriveAt p = drive_at(J == 0 ? m_.joint1 : m_.joint2, R, ws, in.joint_V[J], in.joint_on[J], w_m);
        motor = {{in.joint_V[J], in.joint_on[J] ? 1.0 : 0.0, spring, q.omega_j_rad_s, s.drive_speed[L][2 + J]},
                 w_m, p.current_A, p.electrical_W, p.copper_W, p.friction_W, 0};
      }
      d.drive_speed[L][2 + J] = w_m;
      const double damper = B * (w_m - q.omega_j_rad_s);
      d.joints[L][J].theta_m_rad = w_m;
      d.joints[L][J].theta_j_rad = q.omega_j_rad_s;
      d.joints[L][J].omega_j_rad_s = (spring + damper + u.joint_load_Nm[L][J]) / m_.link_inertia_kgm2;
      d.electrical_J += motor.electrical_W;
      d.copper_J += motor.copper_W;
      d.friction_J += motor.friction_W;
      d.damping_J += damper * (w_m - q.omega_j_rad_s);
      d.push_J += u.joint_load_Nm[L][J] * q.omega_j_rad_s;
      if (out) out->legs[L].joint[J] = {w_m, motor.current_A};
    }
    if (out) {
      WheelLegOutputs::Leg& o = out->legs[L];
      o.hip = {w_hip, hip.current_A};
      o.wheel = {w_wheel, wheel.current_A};
      o.rim_mps = r * w_wheel;
      o.rubber_N = a.n_rubber;
      o.omni_N = a.n_omni;
      o.slip_mps = std::sqrt(slip_along * slip_along + a.v_across * a.v_across);
      o.fx_N = gx;
      o.fy_N = gy;
    }
  }
  d.vx_mps = fx / m_.mass_kg;
  d.vy_mps = fy / m_.mass_kg;
  d.omega_rad_s = tz / m_.yaw_inertia_kgm2;
}

void WheelLegPlant::advance(WheelLegState& s, const WheelLegInputs& u, double h) const {
  WheelLegState k1, k2, k3, k4;
  rates(s, u, k1, nullptr);
  rates(plus(s, 0.5 * h, k1), u, k2, nullptr);
  rates(plus(s, 0.5 * h, k2), u, k3, nullptr);
  rates(plus(s, h, k3), u, k4, nullptr);
  // s += h/6 (k1 + 2 k2 + 2 k3 + k4), one term after the other
  const double h6 = h / 6, h3 = h / 3;
  each_field([h6, h3](double& y, const double& d1, const double& d2, const double& d3, const double& d4) {
    y += h6 * d1;
    y += h3 * d2;
    y += h3 * d3;
    y += h6 * d4;
  }, s, k1, k2, k3, k4);
  s.drive_speed = k4.drive_speed;
}

WheelLegOutputs WheelLegPlant::outputs(const WheelLegState& s, const WheelLegInputs& u) const {
  WheelLegOutputs out;
  WheelLegState d;
  rates(s, u, d, &out);
  return out;
}

double WheelLegPlant::kinetic_J(const WheelLegState& s) const {
  double e = 0.5 * m_.mass_kg * (s.vx_mps * s.vx_mps + s.vy_mps * s.vy_mps) + 0.5 * m_.yaw_inertia_kgm2 * s.omega_rad_s * s.omega_rad_s;
  for (const auto& leg : s.joints)
    for (const auto& q : leg) e += 0.5 * m_.link_inertia_kgm2 * q.omega_j_rad_s * q.omega_j_rad_s;
  return e;
}

double WheelLegPlant::spring_J(const WheelLegState& s) const {
  double e = 0;
  for (const auto& leg : s.joints)
    for (const auto& q : leg) e += 0.5 * m_.spring_K_Nm_per_rad * (q.theta_m_rad - q.theta_j_rad) * (q.theta_m_rad - q.theta_j_rad);
  return e;
}

} // namespace rig::sim
