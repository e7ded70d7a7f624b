// The simulation loop: board ticks at the control rate over RK4 physics steps, each step split at
// the valves' PWM edges and the disturbances' start and end so nothing is integrated across a jump.
// Every time is an integer count times its period (tick * period, step * dt), never a sum.
#include "rig/sim/airsat_run.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <fmt/format.h>

#include "airsat/airsat_app.hpp"
#include "righost/host_io.hpp"
#include "rig/sim/airsat_plant.hpp"
#include "rig/sim/envelope.hpp"
#include "rig/sim/reference.hpp"
#include "rig/sim/run_timeline.hpp"
#include "rig/sim/sensors.hpp"
#include "rig/sim/valve.hpp"

namespace rig::sim {

namespace {

constexpr double eps_s = 1e-12;

// the board's stored trajectory is the reference; the board's t_run_s is a sum of periods, so
// it is read as the tick it stands for, k = round(t / period), and answered at k * period
struct ReferenceSource final : righost::Trajectory<double>::Source {
  const Reference* ref = nullptr;
  double period_s = 0;
  std::int64_t last_k = 0; //!< the sample commanded last
  bool at(double t, double (&s)[6]) override {
    const std::int64_t k = std::llround(t / period_s);
    if (!ref->at(static_cast<double>(k) * period_s, s)) return false;
    last_k = k;
    return true;
  }
};

airsat::Config<double> board_config(const AirsatModel& m, const AirsatPlant& plant, const rigfw::LqiGains<double>& gains,
                                    const Scenario& sc, bool cutoff) {
  airsat::Config<double> c;
  c.board.countdown_ms = static_cast<uint32_t>(std::llround(m.countdown_s * 1000));
  c.gains = gains;
  c.valves.nozzle_thrust_N = plant.nominal_nozzle_thrust_N();
  c.valves.nozzles_per_valve = m.nozzles_per_valve;
  c.motor.wheel_inertia_kgm2 = m.wheel_inertia_kgm2();
  c.motor.accel_max_rad_s2 = m.wheel_accel_max_rad_s2;
  c.motor.speed_full_scale_rad_s = m.driver_speed_full_scale_rad_s;
  c.motor.duty_max = m.motor_duty_max;
  c.motor.integrate_ramped = m.wheel_integrates_ramped;
  c.motor.cutoff = cutoff;
  c.motor.cutoff_torque_Nm = m.cutoff_torque_Nm;
  c.motor.cutoff_omega_error_rad_s = m.cutoff_omega_error_rad_s;
  c.mahony = {m.mahony_kp, m.mahony_ki};
  c.control_period_s = m.control_period_s;
  c.attitude = sc.attitude == AttitudeSensing::imu ? airsat::Sensing::imu : airsat::Sensing::pose;
  c.position = sc.position == PositionSensing::imu ? airsat::Sensing::imu : airsat::Sensing::pose;
  return c;
}

// the DEC 50/5: set value from the PWM duty; below its minimum command it runs at minimum speed (7.2.1)
DriverInput driver_input(const AirsatModel& m, const righost::MotorDriver<double>& pins, bool min_speed) {
  DriverInput d;
  d.enabled = pins.enable;
  if (!d.enabled) return d;
  const double v_in = pins.duty * m.driver_input_full_scale_V;
  const double speed = min_speed && v_in < m.driver_min_command_V ? m.driver_min_speed_rad_s : pins.duty * m.driver_speed_full_scale_rad_s;
  d.set_rad_s = pins.reverse ? -speed : speed;
  d.min_speed = min_speed && v_in < m.driver_min_command_V;
  return d;
}

const std::vector<std::string>& log_columns() {
  static const std::vector<std::string> c = {
      "t", "state", "t_ref", "x", "y", "theta", "vx", "vy", "omega", "x_ref", "y_ref", "theta_ref", "vx_ref", "vy_ref",
      "omega_ref", "e_x", "e_y", "e_theta", "e_pos", "x_est", "y_est", "theta_est", "omega_est", "Fx", "Fy", "tau",
      "Fx_body", "Fy_body", "duty_px", "duty_mx", "duty_py", "duty_my", "wheel_speed", "wheel_speed_cmd", "motor_enable",
      "motor_voltage", "motor_current", "motor_torque", "tank_pressure", "supply_pressure", "gas_used"};
  return c;
}

bool finite(const AirsatState& s) {
  return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.theta) && std::isfinite(s.vx) && std::isfinite(s.vy) &&
         std::isfinite(s.omega) && std::isfinite(s.wheel_rad_s) && std::isfinite(s.current_A) && std::isfinite(s.gas_kg);
}

} // namespace

RunSummary run_airsat(const AirsatModel& m, const rigfw::LqiGains<double>& gains, const Scenario& sc, const RunOptions& opt,
                      const Reference& ref, std::ostream& out, const std::string& provenance) {
  // the board ticks on physics step boundaries
  const double period = m.control_period_s;
  // at most 1e9 steps a tick, so the count stays exact in an integer
  if (!(opt.dt_s > 0) || !(period / opt.dt_s < 1e9 + 0.5))
    fail_usage(fmt::format("--dt {} s must divide the board's control period {} s (at most 1e9 steps a period)", opt.dt_s, period));
  const auto steps_per_tick = static_cast<std::int64_t>(std::llround(period / opt.dt_s));
  if (steps_per_tick < 1 || std::abs(static_cast<double>(steps_per_tick) * opt.dt_s - period) > 1e-9 * period)
    fail_usage(fmt::format("--dt {} s must divide the board's control period {} s", opt.dt_s, period));
  const double dt = period / static_cast<double>(steps_per_tick);
  const RunTimeline tl = plan_run(m, sc, ref, opt.max_time_s);

  const AirsatPlant plant(m, sc.surface, sc.thrusters);
  AirsatState s = sc.initial;
  s.gas_kg = plant.full_tank_kg();
  const bool cutoff = opt.cutoff.value_or(sc.cutoff);
  const airsat::Config<double> cfg = board_config(m, plant, gains, sc, cutoff);
  airsat::App<double> app(cfg);

  // the host hal the board runs on
  righost::Clock clock;
  righost::Serial serial;
  righost::Valves<double> valves_pins;
  righost::MotorDriver<double> motor_pins;
  righost::Imu<double> imu_pins;
  righost::PoseSource<double> pose_pins;
  righost::Trajectory<double> trajectory;
  ReferenceSource source;
  source.ref = &ref;
  source.period_s = period;
  trajectory.source = &source;
  airsat::Io<double> io{clock, serial, valves_pins, motor_pins, imu_pins, pose_pins, trajectory};
  ImuModel imu(m, period, sc.gyro_bias_rad_s, sc.accel_bias_m_s2, opt.seed);
  TrackerModel tracker(m, period, opt.seed + 1);
  std::mt19937_64 disturbance_rng(opt.seed + 2);
  std::normal_distribution<double> normal(0.0, 1.0);

  // timed commands: the start line, then the scenario's own
  struct Command {
    std::int64_t tick;
    std::string line;
  };
  std::vector<Command> commands;
  if (sc.actuation) commands.push_back({tl.start_tick, "start"});
  for (const auto& e : sc.events)
    if (e.kind == ScenarioEvent::Kind::command) commands.push_back({first_tick_at(e.t_s, period), e.line});
  std::stable_sort(commands.begin(), commands.end(), [](const Command& a, const Command& b) { return a.tick < b.tick; });
  std::size_t next_command = 0;
  const bool uses_imu = sc.attitude == AttitudeSensing::imu || sc.position == PositionSensing::imu;
  const bool uses_tracker = sc.attitude == AttitudeSensing::tracker || sc.position == PositionSensing::tracker;
  const bool uses_random = std::any_of(sc.events.begin(), sc.events.end(), [](const ScenarioEvent& e) { return e.kind == ScenarioEvent::Kind::random_force; });

  const ValveParams vp{m.pwm_period_s, m.valve_min_duty, m.valve_max_duty, m.valve_filter_tau_s};
  std::array<ValveState, 4> valves{};
  double valve_cmd[4] = {};
  std::int64_t pwm_k = 0;
  double next_pwm_t = 0;
  DriverInput driver;
  double rand_f[3] = {};

  // the disturbance force and torque (world frame) at time t
  const auto disturbance = [&](double t, AirsatInput& u) {
    for (const auto& e : sc.events) {
      if (!(t >= e.t_s && t < e.t_s + e.duration_s)) continue;
      if (e.kind == ScenarioEvent::Kind::force) {
        u.fx_ext_N += e.fx_N;
        u.fy_ext_N += e.fy_N;
      } else if (e.kind == ScenarioEvent::Kind::torque) {
        u.torque_ext_Nm += e.torque_Nm;
      } else if (e.kind == ScenarioEvent::Kind::random_force) {
        u.fx_ext_N += e.sigma_N * rand_f[0];
        u.fy_ext_N += e.sigma_N * rand_f[1];
        u.torque_ext_Nm += e.sigma_Nm * rand_f[2];
      }
    }
  };

  io::CsvWriter log(out, io::CsvWriter::Options{opt.precision, 32u << 20, false});
  log.comments(ref.comments(), provenance);
  log.header(log_columns());
  std::vector<double> row(log_columns().size());

  RunSummary sum;
  sum.scenario = sc.name;
  const double gas0 = s.gas_kg;
  double sum_pos = 0, sum_head = 0;
  std::optional<std::int64_t> last_unsettled_k; // the last sample with an error out of its band
  bool unsettled_now = false;                   // at the last RUNNING tick
  double v_prev[2] = {s.vx, s.vy};
  // a command under half a PWM count is no command (the timer outputs 0): residue is not counted
  const double least_duty = 0.5 / m.pwm_counts;

  for (std::int64_t n = 0;; ++n) {
    // a tick's time is its count times the period (the log's t), a step's its count times dt
    const double t = n % steps_per_tick == 0 ? tl.time_s(n / steps_per_tick) : static_cast<double>(n) * dt;
    if (n % steps_per_tick == 0) {
      const std::int64_t tick = n / steps_per_tick;
      // scenario events that take effect at ticks: valve faults, serial lines, random forces
      for (const auto& e : sc.events)
        if (e.kind == ScenarioEvent::Kind::valve_fault && tick >= first_tick_at(e.t_s, period)) valves[static_cast<std::size_t>(e.valve)].fault = e.fault;
      while (next_command < commands.size() && commands[next_command].tick <= tick) serial.send_line(commands[next_command++].line);
      if (uses_random)
        for (double& r : rand_f) r = normal(disturbance_rng);
      // sensors
      AirsatOutputs o;
      AirsatState ds;
      AirsatInput probe;
      probe.driver = driver;
      plant.derivative(s, probe, ds, &o);
      const double ax = (s.vx - v_prev[0]) / period, ay = (s.vy - v_prev[1]) / period;
      v_prev[0] = s.vx;
      v_prev[1] = s.vy;
      // noise is drawn only for the sensors in use (each has its own seeded stream)
      if (uses_imu) {
        const ImuReading r = imu.sample(s, tick == 0 ? 0.0 : ax, tick == 0 ? 0.0 : ay);
        for (int i = 0; i < 3; ++i) {
          imu_pins.sample.gyro_rad_s[i] = r.gyro[i];
          imu_pins.sample.accel_m_s2[i] = r.accel[i];
        }
      } else {
        imu_pins.sample = {};
        imu_pins.sample.gyro_rad_s[2] = s.omega;
        imu_pins.sample.accel_m_s2[2] = m.gravity_m_s2;
      }
      const double truth[6] = {s.x, s.y, s.theta, s.vx, s.vy, s.omega};
      double tracked[6] = {};
      if (uses_tracker) tracker.sample(s, tracked);
      double sensed[6];
      for (int i = 0; i < 6; ++i) {
        const bool pos = i == 0 || i == 1 || i == 3 || i == 4;
        const bool use_tracker = pos ? sc.position == PositionSensing::tracker : sc.attitude == AttitudeSensing::tracker;
        sensed[i] = use_tracker ? tracked[i] : truth[i];
      }
      pose_pins.sample.state = rigfw::planar_from_vector(sensed);
      // the board's tick
      clock.now = static_cast<std::uint32_t>(std::llround(t * 1000.0));
      app.tick(io);
      const auto& tel = app.telemetry();
      for (int j = 0; j < 4; ++j) valve_cmd[j] = valves_pins.duty[j];
      driver = driver_input(m, motor_pins, sc.driver_min_speed);
      if (driver.enabled) {
        probe.driver = driver;
        plant.derivative(s, probe, ds, &o);
      } else {
        o.motor_V = 0;
        o.motor_torque_Nm = 0;
      }

      // statistics over RUNNING ticks
      const double ex = s.x - tel.x_ref.x, ey = s.y - tel.x_ref.y, eth = s.theta - tel.x_ref.theta;
      const double epos = std::hypot(ex, ey);
      const bool running = tel.state == rigfw::BoardState::running;
      if (running) {
        ++sum.running_ticks;
        sum_pos += epos;
        sum_head += std::abs(eth);
        sum.max_position_error_m = std::max(sum.max_position_error_m, epos);
        sum.max_heading_error_rad = std::max(sum.max_heading_error_rad, std::abs(eth));
        unsettled_now = epos > opt.settle_position_m || std::abs(eth) > opt.settle_heading_rad;
        if (unsettled_now) last_unsettled_k = source.last_k;
        for (int j = 0; j < 4; ++j) {
          sum.valve_saturated_ticks += tel.duty[j] >= 1.0;
          sum.valve_below_min_ticks += tel.duty[j] >= least_duty && tel.duty[j] < m.valve_min_duty;
        }
        sum.motor_duty_capped_ticks += tel.motor.enable && tel.motor.duty >= m.motor_duty_max;
        sum.motor_cutoff_ticks += cutoff && !tel.motor.enable;
      }
      // the run ends on the time line's last tick even after a stop; beyond the envelope, here
      const bool last = tick == tl.end_tick;
      const std::string breach = envelope_breach(m, s, running ? std::optional<double>(epos) : std::nullopt);

      if (tick % opt.log_every == 0 || last || !breach.empty()) {
        std::size_t k = 0;
        const auto put = [&](double v) { row[k++] = v; };
        put(t);
        put(static_cast<double>(tel.state));
        put(ref.t0_s() + static_cast<double>(source.last_k) * period); // the reference's own t of x_ref
        for (double v : truth) put(v);
        put(tel.x_ref.x);
        put(tel.x_ref.y);
        put(tel.x_ref.theta);
        put(tel.x_ref.vx);
        put(tel.x_ref.vy);
        put(tel.x_ref.omega);
        put(ex);
        put(ey);
        put(eth);
        put(epos);
        put(tel.x_est.x);
        put(tel.x_est.y);
        put(tel.x_est.theta);
        put(tel.x_est.omega);
        for (double v : tel.u_world) put(v);
        put(tel.f_body.x);
        put(tel.f_body.y);
        for (double v : tel.duty) put(v);
        put(s.wheel_rad_s);
        put(tel.wheel_speed_cmd_rad_s);
        put(tel.motor.enable ? 1.0 : 0.0);
        put(o.motor_V);
        put(s.current_A);
        put(o.motor_torque_Nm);
        put(o.tank_Pa);
        put(o.supply_Pa);
        put(gas0 - s.gas_kg);
        log.row(row);
      }
      // a diverged run's log ends on the row that shows it, a whole line
      if (!breach.empty()) {
        log.finish();
        fail_operation(fmt::format("diverged at t = {} s: {}", t, breach));
      }
      if (last) break;
    }

    // one physics step, split where a valve closes, a PWM period starts or a disturbance changes
    const double t1 = static_cast<double>(n + 1) * dt;
    double tc = t;
    while (tc < t1 - eps_s) {
      if (tc >= next_pwm_t - eps_s) {
        for (std::size_t j = 0; j < 4; ++j) valve_period_start(vp, valves[j], valve_cmd[j], next_pwm_t);
        next_pwm_t = static_cast<double>(++pwm_k) * m.pwm_period_s;
      }
      double te = std::min(t1, next_pwm_t);
      for (const auto& v : valves) {
        const double ct = valve_close_time(vp, v);
        if (ct > tc + eps_s && ct < te) te = ct;
      }
      for (const auto& e : sc.events) {
        if (e.kind == ScenarioEvent::Kind::valve_fault || e.kind == ScenarioEvent::Kind::command) continue;
        for (double b : {e.t_s, e.t_s + e.duration_s})
          if (b > tc + eps_s && b < te) te = b;
      }
      AirsatInput u;
      const double mid = 0.5 * (tc + te);
      for (std::size_t j = 0; j < 4; ++j) u.valve_open[j] = valve_open_at(vp, valves[j], mid);
      u.driver = driver;
      disturbance(mid, u);
      // motor energy drawn over the segment (left point)
      bool limited = false;
      const double v = plant.driver_voltage(s, driver, &limited);
      sum.motor_energy_J += std::max(0.0, v * s.current_A) * (te - tc);
      plant.advance(s, u, te - tc);
      tc = te;
    }
    if (!finite(s)) {
      log.finish();
      fail_operation(fmt::format("diverged at t = {} s: the state is no longer finite", t1));
    }
    // extremes at every physics step
    bool limited = false;
    const double v = plant.driver_voltage(s, driver, &limited);
    sum.motor_voltage_limited_steps += limited;
    sum.max_motor_voltage_V = std::max(sum.max_motor_voltage_V, std::abs(v));
    sum.max_motor_current_A = std::max(sum.max_motor_current_A, std::abs(s.current_A));
    sum.max_motor_torque_Nm = std::max(sum.max_motor_torque_Nm, std::abs(m.kc_Nm_per_A * s.current_A));
    sum.max_wheel_speed_rad_s = std::max(sum.max_wheel_speed_rad_s, std::abs(s.wheel_rad_s));
  }
  log.finish();

  sum.duration_s = tl.time_s(tl.end_tick);
  sum.running_s = static_cast<double>(sum.running_ticks) * period;
  if (sum.running_ticks > 0) {
    sum.mean_position_error_m = sum_pos / static_cast<double>(sum.running_ticks);
    sum.mean_heading_error_rad = sum_head / static_cast<double>(sum.running_ticks);
  }
  // settled when the last RUNNING tick was in both bands: after the last one that was not
  if (sum.running_ticks > 0 && !unsettled_now)
    sum.settle_time_s = last_unsettled_k ? static_cast<double>(*last_unsettled_k + 1) * period : 0.0;
  sum.gas_used_kg = gas0 - s.gas_kg;
  sum.gas_left_kg = s.gas_kg;
  const double rate = sum.duration_s > 0 ? sum.gas_used_kg / sum.duration_s : 0;
  sum.time_left_s = rate > 0 ? plant.usable_gas_kg(s) / rate : HUGE_VAL; // 0 once the bearings have lost their lift
  sum.final_state = rigfw::state_name(app.state());
  return sum;
}

} // namespace rig::sim
