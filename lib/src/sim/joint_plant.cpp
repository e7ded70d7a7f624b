// The spring joint with Coulomb friction, integrated in pieces of constant friction sign: the
// equation is smooth within a piece, and each piece ends where the rate passes zero.
#include "rig/sim/joint_plant.hpp"

#include <cmath>

namespace rig::sim {

namespace {

double sign(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }

// bisection steps to find where the rate passes zero: the bracket shrinks to 2^-60 of a step
constexpr int zero_search_steps = 60;

} // namespace

JointPlant::JointPlant(const JointModel& m)
    : k_(m.stiffness_Nm_per_rad), b_(m.damping_Nms_per_rad), fc_(m.friction_Nm), inv_j_(1.0 / m.inertia_kgm2()) {}

bool JointPlant::holds(double angle_rad) const { return std::abs(k_ * angle_rad) <= fc_; }

JointTorques JointPlant::torques(const JointState& s) const {
  JointTorques q;
  q.spring_Nm = -k_ * s.angle_rad;
  q.damper_Nm = -b_ * s.rate_rad_s;
  // sliding: against the motion; at rest: what the spring asks, up to f_c
  if (s.rate_rad_s != 0)
    q.friction_Nm = -fc_ * sign(s.rate_rad_s);
  else
    q.friction_Nm = std::abs(q.spring_Nm) <= fc_ ? -q.spring_Nm : -fc_ * sign(q.spring_Nm);
  return q;
}

void JointPlant::rk4(double& th, double& w, double d, double h) const {
  // dw/dt = (-k th - B w - f_c d) / J
  const auto acc = [&](double a, double v) { return (-k_ * a - b_ * v - fc_ * d) * inv_j_; };
  const double k1t = w, k1w = acc(th, w);
  const double k2t = w + 0.5 * h * k1w, k2w = acc(th + 0.5 * h * k1t, w + 0.5 * h * k1w);
  const double k3t = w + 0.5 * h * k2w, k3w = acc(th + 0.5 * h * k2t, w + 0.5 * h * k2w);
  const double k4t = w + h * k3w, k4w = acc(th + h * k3t, w + h * k3w);
  th += h / 6.0 * (k1t + 2 * k2t + 2 * k3t + k4t);
  w += h / 6.0 * (k1w + 2 * k2w + 2 * k3w + k4w);
}

void JointPlant::advance(JointState& s, double h_s) const {
  double left = h_s;
  while (left > 0 && !s.stuck) {
    // at rest: friction holds it, or the spring starts it towards its rest angle
    if (s.rate_rad_s == 0 && holds(s.angle_rad)) {
      s.stuck = true;
      break;
    }
    const double d = s.rate_rad_s != 0 ? sign(s.rate_rad_s) : sign(-s.angle_rad);
    double th = s.angle_rad, w = s.rate_rad_s;
    rk4(th, w, d, left);
    if (sign(w) != -d) {
      // the motion keeps its direction over the rest of the step (or just stops at its end)
      s.angle_rad = th;
      s.rate_rad_s = w;
      break;
    }
    // the rate passes zero inside: find where, stop there, then stick or turn back
    double lo = 0, hi = left;
    for (int i = 0; i < zero_search_steps; ++i) {
      const double mid = 0.5 * (lo + hi);
      double t2 = s.angle_rad, w2 = s.rate_rad_s;
      rk4(t2, w2, d, mid);
      (sign(w2) == -d ? hi : lo) = mid;
    }
    double t2 = s.angle_rad, w2 = s.rate_rad_s;
    rk4(t2, w2, d, hi);
    s.angle_rad = t2;
    s.rate_rad_s = 0;
    ++s.stops;
    left -= hi;
  }
}

} // namespace rig::sim
