// Sampling a plan at t = k*dt: the profile gives s, v, a along the move; the path gives the
// point, tangent T and curvature k, so (world frame, N = T turned by +90 degrees)
//   p = r(s),  v = v*T,  a = a*T + v^2*k*N,  and for a tangent heading
//   theta = atan2(T),  omega = k*v,  alpha = dk/ds*v^2 + k*a.
#include <cmath>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rig/traj/sampler.hpp"

namespace rig::traj {

namespace {
// samples after the requested end that a lagging heading may take to settle
constexpr std::size_t max_settle_samples = 10'000'000;
} // namespace

// the most samples one run may write (10^9 rows is already some 150 GB of CSV)
constexpr double max_samples = 1e9;

Sampler::Sampler(const Plan& plan)
    : plan_(plan), limiter_(plan.heading.omega_max, plan.heading.alpha_max) {
  if (!(plan.period_s > 0) || !std::isfinite(plan.period_s))
    fail_usage(fmt::format("--dt {} is not positive; expected the sample period in s > 0", plan.period_s));
  if (!(plan.duration_s >= 0) || !std::isfinite(plan.duration_s))
    fail_usage(fmt::format("--duration {} is not a time >= 0 in s", plan.duration_s));
  double t = 0, s = 0;
  for (const Move& m : plan.moves) {
    move_start_.push_back(t);
    s_start_.push_back(s);
    t += m.profile.duration_s();
    if (m.path) s += m.profile.distance();
  }
  motion_end_ = t;
  moving_end_ = !plan.moves.empty() && plan.moves.back().path && plan.moves.back().profile.v_end() > 0;
  if (moving_end_ && plan.duration_s > motion_end_ * (1 + 1e-12))
    fail_usage(fmt::format("--duration {} would hold the end pose, but the motion arrives there at --v-end {} m/s after {} s; "
                           "expected no --duration, or --v-end 0",
                           plan.duration_s, plan.moves.back().profile.v_end(), motion_end_));
  if (plan.duration_s > 0 && plan.duration_s < motion_end_ * (1 - 1e-12))
    fail_usage(fmt::format("--duration {} is shorter than the motion, which takes {} s; expected at least that", plan.duration_s,
                           motion_end_));
  // refuse a sample count no file could hold (and that would overflow the index)
  const double samples = std::max(motion_end_, plan.duration_s) / plan.period_s;
  if (!(samples <= max_samples))
    fail_usage(fmt::format("the trajectory lasts {} s, which at --dt {} s is {:.3g} samples; expected at most {:.0g} "
                           "(a longer --dt, a shorter --duration, or faster limits)",
                           std::max(motion_end_, plan.duration_s), plan.period_s, samples, max_samples));
  last_theta_ = plan.start_theta_rad;
}

// the sample of the plan at time t, before any heading limits
Sample Sampler::evaluate(double t) {
  Sample out;
  out.t = t;
  if (plan_.moves.empty()) {
    out.x = plan_.start_position.x();
    out.y = plan_.start_position.y();
    out.theta = plan_.start_theta_rad;
    return out;
  }
  while (move_ + 1 < plan_.moves.size() && t >= move_start_[move_ + 1]) ++move_;
  const Move& m = plan_.moves[move_];
  const bool ended = t >= motion_end_;
  // after the motion: the end pose, held at rest (or the end itself, reached at --v-end)
  const ProfileState st = ended && !moving_end_ ? ProfileState{m.profile.distance(), 0, 0, 0} : m.profile.at(t - move_start_[move_]);
  if (!m.path) {
    // a turn in place
    out.x = m.position.x();
    out.y = m.position.y();
    out.s = s_start_[move_];
    out.theta = m.theta_start_rad + m.direction * st.s;
    out.omega = m.direction * st.v;
    out.alpha = m.direction * st.a;
    if (ended) out.theta = m.theta_start_rad + m.direction * m.profile.distance();
    last_theta_ = out.theta;
    return out;
  }
  const PathPoint pp = m.path->at(st.s);
  const Vec2 n(-pp.tangent.y(), pp.tangent.x());
  const Vec2 a_world = st.a * pp.tangent + st.v * st.v * pp.curvature_1pm * n;
  out.s = s_start_[move_] + st.s;
  out.x = pp.p_world.x();
  out.y = pp.p_world.y();
  out.vx = st.v * pp.tangent.x();
  out.vy = st.v * pp.tangent.y();
  out.ax = a_world.x();
  out.ay = a_world.y();
  if (plan_.heading.mode == HeadingSpec::Mode::fixed) {
    out.theta = plan_.heading.fixed_rad;
  } else {
    out.theta = unwrap_near(std::atan2(pp.tangent.y(), pp.tangent.x()), last_theta_);
    out.omega = pp.curvature_1pm * st.v;
    out.alpha = pp.dcurvature_ds_1pm2 * st.v * st.v + pp.curvature_1pm * st.a;
  }
  last_theta_ = out.theta;
  return out;
}

// k/rate when the rate is a whole number of hertz (0.1 s -> k/10: the shortest decimal of k*dt)
double Sampler::time_of(std::size_t k) const {
  const double dt = plan_.period_s;
  const double rate = std::round(1.0 / dt);
  return std::fabs(rate * dt - 1) < 1e-12 ? static_cast<double>(k) / rate : static_cast<double>(k) * dt;
}

bool Sampler::next(Sample& out) {
  if (done_) return false;
  const double dt = plan_.period_s;
  // the last requested sample: the first at or after the end of the motion, and at the duration
  std::size_t k_motion = static_cast<std::size_t>(std::max(0.0, std::ceil(motion_end_ / dt)));
  while (k_motion > 0 && time_of(k_motion - 1) >= motion_end_) --k_motion;
  while (time_of(k_motion) < motion_end_) ++k_motion;
  const auto k_duration = static_cast<std::size_t>(std::floor(plan_.duration_s / dt + 1e-9));
  const std::size_t k_end = std::max(k_motion, k_duration);
  double t = time_of(k_);
  // a motion that ends moving ends with a shorter period, exactly at its end
  if (moving_end_ && t >= motion_end_ - 1e-9 * dt) t = motion_end_;
  out = evaluate(t);
  const bool last = moving_end_ ? t >= motion_end_ : k_ >= k_end;
  const bool limit = plan_.heading.limited() && plan_.heading.mode == HeadingSpec::Mode::tangent && !plan_.moves.empty() &&
                     plan_.moves.front().path;
  bool settled = true;
  if (limit) {
    // the heading follows the tangent within its limits and may lag behind it
    if (k_ == 0) limiter_.reset(out.theta, out.omega);
    else limiter_.step(out.theta, out.omega, t - t_prev_);
    settled = limiter_.settled(out.theta, out.omega);
    // once settled at the end, the end pose is the target's exactly (a step below 1e-12)
    if (!(last && settled)) {
      out.theta = limiter_.theta();
      out.omega = limiter_.omega();
    }
    out.alpha = limiter_.alpha();
  }
  if (last && (settled || moving_end_)) done_ = true;
  if (k_ >= k_end + max_settle_samples)
    fail_operation(fmt::format("the heading did not reach the path's tangent within {} samples after the motion; "
                               "expected --omega-max and --alpha-max that let it follow",
                               max_settle_samples));
  ++k_;
  t_prev_ = t;
  return true;
}

std::vector<Sample> sample_all(const Plan& plan) {
  Sampler sampler(plan);
  std::vector<Sample> out;
  Sample s;
  while (sampler.next(s)) out.push_back(s);
  return out;
}

} // namespace rig::traj
