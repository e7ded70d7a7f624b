// kin-solve's twist jobs: body twist -> steering and wheel speeds, and back (odometry).
#include <array>
#include <cmath>
#include <istream>
#include <ostream>

#include <fmt/format.h>

#include "rig/io/csv.hpp"
#include "rig/kin/odometry.hpp"
#include "rig/kin/solve.hpp"
#include "rig/kin/steering.hpp"
#include "solve_jobs.hpp"
#include "table_io.hpp"

namespace rig::kin::detail {

namespace {

// rows where something was flagged, for the summary on a terminal or with --verbose
struct Counts {
  std::size_t rows = 0, desaturated = 0;
  std::array<std::size_t, leg_count> at_icr{}, over_rate{};
};

void print_summary(std::ostream& err, const Model& model, const Counts& c, bool timed) {
  auto per_leg = [](const std::array<std::size_t, leg_count>& n) {
    return fmt::format("leg0 {}, leg1 {}, leg2 {}, leg3 {}", n[0], n[1], n[2], n[3]);
  };
  err << fmt::format("kin-solve: {} rows; {} desaturated (scale < 1); at the centre of rotation: {}\n", c.rows,
                     c.desaturated, per_leg(c.at_icr));
  if (timed)
    err << fmt::format("kin-solve: warning: steering faster than {} rad/s: {}\n", model.steer_rate_max_rad_s, per_leg(c.over_rate));
}

} // namespace

int forward_twist(const SolveOptions& options, const Model& model, io::CsvReader& reader, io::CsvWriter& writer,
                  std::ostream& err, const io::Provenance& provenance) {
  // the body twist (v, vn, omega), or a world-frame trajectory (theta, vx, vy, omega) as
  // gen-trajectory writes it, rotated into the body frame: v = cos(theta) vx + sin(theta) vy,
  // vn = -sin(theta) vx + cos(theta) vy
  const bool world = !reader.find("v") && !reader.find("vn") && reader.find("vx") && reader.find("vy");
  const char* needed_by = world ? "a world-frame trajectory (theta, vx, vy, omega)"
                                : "the forward twist (v, vn, omega, or a world-frame theta, vx, vy, omega)";
  const std::size_t iv = need(reader, world ? "vx" : "v", needed_by);
  const std::size_t ivn = need(reader, world ? "vy" : "vn", needed_by);
  const std::size_t iw = need(reader, "omega", needed_by);
  const std::size_t itheta = world ? need(reader, "theta", needed_by) : 0;
  const auto it = time_column(reader);
  const bool motor = options.units == Units::motor;

  // legs' steering and wheel columns, then the flags, then the desaturation scale
  std::vector<std::string> produced;
  if (world) produced = {"v", "vn"};
  for (int l = 0; l < leg_count; ++l) {
    produced.push_back(leg_column(l, "steer"));
    if (motor) {
      produced.push_back(leg_column(l, "wheel_rad_s"));
      produced.push_back(leg_column(l, "motor_rad_s"));
    } else {
      produced.push_back(leg_column(l, "wheel"));
    }
  }
  for (int l = 0; l < leg_count; ++l) produced.push_back(leg_column(l, "icr"));
  if (it)
    for (int l = 0; l < leg_count; ++l) produced.push_back(leg_column(l, "over_rate"));
  produced.emplace_back("scale");
  RowLayout layout(reader, produced);
  writer.comments(reader.take_comments(), provenance);
  if (world) writer.comment("# kin-solve: read a world-frame trajectory (theta, vx, vy, omega); v, vn are its velocity in the body frame");
  writer.header(layout.header());

  const SteerOptions steer_options{options.centre, options.hold_speed_mps};
  SteerState state;
  Counts counts;
  while (next_row(reader, writer)) {
    Twist twist{reader[iv], reader[ivn], reader[iw]};
    if (world) {
      const double c = std::cos(reader[itheta]), s = std::sin(reader[itheta]);
      twist = Twist{c * reader[iv] + s * reader[ivn], -s * reader[iv] + c * reader[ivn], reader[iw]};
    }
    const std::optional<double> t = it ? std::optional<double>(reader[*it]) : std::nullopt;
    const SteerCommand cmd = steer(model, steer_options, state, twist, t);
    double* out = layout.begin_row(reader);
    if (world) {
      *out++ = twist.v;
      *out++ = twist.vn;
    }
    for (std::size_t l = 0; l < leg_count; ++l) {
      *out++ = cmd.steer_rad[l];
      if (motor) {
        // rim speed -> wheel shaft -> motor shaft through the gearbox
        const double wheel_rad_s = cmd.wheel_mps[l] / model.wheel_radius_m;
        *out++ = wheel_rad_s;
        *out++ = wheel_rad_s * model.wheel_gear_ratio;
      } else {
        *out++ = cmd.wheel_mps[l];
      }
    }
    for (std::size_t l = 0; l < leg_count; ++l) {
      *out++ = cmd.at_icr[l] ? 1.0 : 0.0;
      counts.at_icr[l] += cmd.at_icr[l] ? 1 : 0;
    }
    if (it)
      for (std::size_t l = 0; l < leg_count; ++l) {
        *out++ = cmd.over_rate[l] ? 1.0 : 0.0;
        counts.over_rate[l] += cmd.over_rate[l] ? 1 : 0;
      }
    *out = cmd.scale;
    counts.desaturated += cmd.scale < 1.0 ? 1 : 0;
    ++counts.rows;
    writer.row(layout.row());
  }
  writer.finish();
  if (options.summary) {
    if (world) err << "kin-solve: the input is a world-frame trajectory (theta, vx, vy, omega), rotated into the body frame\n";
    print_summary(err, model, counts, it.has_value());
  }
  return 0;
}

int inverse_twist(const SolveOptions& options, const Model& model, io::CsvReader& reader, io::CsvWriter& writer,
                  const io::Provenance& provenance) {
  const bool motor = options.units == Units::motor;
  std::array<std::size_t, leg_count> isteer{}, iwheel{};
  for (int l = 0; l < leg_count; ++l) {
    const auto i = static_cast<std::size_t>(l);
    isteer[i] = need(reader, leg_column(l, "steer"), "--inverse");
    iwheel[i] = need(reader, leg_column(l, motor ? "motor_rad_s" : "wheel"), motor ? "--inverse --units motor" : "--inverse");
  }
  const auto it = options.integrate ? std::optional<std::size_t>(need(reader, "t", "--integrate")) : time_column(reader);
  if (options.integrate) reader.require_increasing(*it);

  std::vector<std::string> produced{"v", "vn", "omega", "residual"};
  if (options.integrate) produced.insert(produced.end(), {"x", "y", "theta"});
  RowLayout layout(reader, produced);
  writer.comments(reader.take_comments(), provenance);
  writer.header(layout.header());

  // motor shaft speed -> rim speed
  const double to_rim = motor ? model.wheel_radius_m / model.wheel_gear_ratio : 1.0;
  const TwistEstimator estimator(model, options.centre);
  Pose pose;
  Twist last_origin;
  double last_t = 0;
  bool first = true;
  std::array<double, leg_count> steer{}, wheel{};
  while (next_row(reader, writer)) {
    for (std::size_t l = 0; l < leg_count; ++l) {
      steer[l] = reader[isteer[l]];
      wheel[l] = reader[iwheel[l]] * to_rim;
    }
    double residual = 0;
    const Twist twist = estimator.solve(steer, wheel, residual);
    double* out = layout.begin_row(reader);
    *out++ = twist.v;
    *out++ = twist.vn;
    *out++ = twist.omega;
    *out++ = residual;
    if (options.integrate) {
      // the previous row's twist held until this row (zero-order hold)
      const double t = reader[*it];
      if (!first) integrate_twist(pose, last_origin, t - last_t);
      last_origin = twist_at_origin(twist, options.centre);
      last_t = t;
      first = false;
      *out++ = pose.x_m;
      *out++ = pose.y_m;
      *out = pose.theta_rad;
    }
    writer.row(layout.row());
  }
  writer.finish();
  return 0;
}

} // namespace rig::kin::detail
