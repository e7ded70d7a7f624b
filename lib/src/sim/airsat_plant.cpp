#include "rig/sim/airsat_plant.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rig::sim {

namespace {

using Vec = std::array<double, AirsatState::size>;

Vec pack(const AirsatState& s) { return {s.x, s.y, s.theta, s.vx, s.vy, s.omega, s.wheel_rad_s, s.current_A, s.gas_kg}; }
AirsatState unpack(const Vec& v) { return {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]}; }

} // namespace

AirsatPlant::AirsatPlant(const AirsatModel& model, const Surface& surface, const ThrusterErrors& errors)
    : m_(model), surface_(surface), errors_(errors) {
  gas_ = NozzleGas{std::numbers::pi / 4 * m_.throat_diameter_m * m_.throat_diameter_m, m_.gas_temperature_K, m_.gamma,
                   m_.gas_constant, m_.ambient_pressure_Pa};
  // the motor's electrical time constant bounds the RK4 substep (stiffness): h <= 1.25 L/R keeps
  // RK4's decay of a current transient within 7 % of the exact exp(-h R/L) per substep
  max_substep_s_ = 1.25 * m_.inductance_H / m_.resistance_ohm;
  // body directions of the four valves' thrust: +x, -x, +y, -y, each turned by its misalignment
  const double base[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (std::size_t j = 0; j < 4; ++j) {
    const double ca = std::cos(errors_.misalignment_rad[j]), sa = std::sin(errors_.misalignment_rad[j]);
    dir_x_[j] = base[j][0] * ca - base[j][1] * sa;
    dir_y_[j] = base[j][0] * sa + base[j][1] * ca;
    scale_[j] = m_.nozzles_per_valve * (1.0 + errors_.asymmetry[j]);
  }
  // constants of derivative(), which runs about a million times a simulated 100 s
  // Appendix A's 9.56 kg taken as the robot with a full tank (an estimate): the rest is dry mass
  dry_mass_ = m_.mass_kg - full_tank_kg();
  inv_inertia_ = 1.0 / m_.inertia_kgm2;
  inv_wheel_inertia_ = 1.0 / m_.wheel_inertia_kgm2();
  inv_inductance_ = 1.0 / m_.inductance_H;
  tank_Pa_per_kg_ = m_.gas_constant * m_.gas_temperature_K / m_.tank_volume_m3;
  bearing_per_Pa_ = 1.0 / std::max(1.0, m_.bearing_regulator_Pa - m_.ambient_pressure_Pa);
  // load capacity of all bearings per pascal of gauge supply (Table 3.1: 525 N each at 4 bar relative)
  lift_N_per_Pa_ = m_.bearings * m_.bearing_load_N / m_.bearing_reference_gauge_Pa;
  // the gas at which capacity equals weight: (g_kg k - p_amb) c = (m_dry + g_kg) g, below the regulator
  const double k = tank_Pa_per_kg_, c = lift_N_per_Pa_, g = m_.gravity_m_s2;
  lift_gas_kg_ = k * c > g ? (m_.ambient_pressure_Pa * c + dry_mass_ * g) / (k * c - g) : HUGE_VAL;
  const auto& G = surface_.slope_gradient_per_m;
  tilted_ = surface_.slope[0] != 0 || surface_.slope[1] != 0 || G[0][0] != 0 || G[0][1] != 0 || G[1][0] != 0 || G[1][1] != 0;
}

const NozzleFlow& AirsatPlant::flow_at(double p) const {
  if (p != cached_p_) {
    cached_p_ = p;
    cached_flow_ = nozzle_flow(gas_, p);
  }
  return cached_flow_;
}

double AirsatPlant::full_tank_kg() const {
  return m_.tank_pressure_Pa * m_.tank_volume_m3 / (m_.gas_constant * m_.gas_temperature_K);
}

double AirsatPlant::nominal_nozzle_thrust_N() const { return nozzle_flow(gas_, m_.thruster_regulator_Pa).thrust_N; }

double AirsatPlant::angular_momentum(const AirsatState& s) const {
  // the wheel's absolute rate is the body's plus its own
  return m_.inertia_kgm2 * s.omega + m_.wheel_inertia_kgm2() * (s.omega + s.wheel_rad_s);
}

bool AirsatPlant::lifted(const AirsatState& s) const { return s.gas_kg > lift_gas_kg_; }

double AirsatPlant::usable_gas_kg(const AirsatState& s) const { return std::max(0.0, s.gas_kg - lift_gas_kg_); }

double AirsatPlant::driver_voltage(const AirsatState& s, const DriverInput& d, bool* limited) const {
  if (limited != nullptr) *limited = false;
  if (!d.enabled) return 0.0;
  // below its minimum command the driver runs at its minimum speed; in the direction the motor
  // turns, if the model reads 7.2.1 so ("reaches this minimum speed and remains at that value"
  // until the command passes 0.1 V the other way), else in the direction pin's
  double set = d.set_rad_s;
  if (d.min_speed && m_.driver_min_speed_keeps_direction && s.wheel_rad_s != 0) set = std::copysign(std::abs(set), s.wheel_rad_s);
  // speed loop: feed-forward of the back-EMF at the set speed plus a proportional correction
  double v = m_.ke_V_per_rad_s * set + m_.driver_speed_gain_V_per_rad_s * (set - s.wheel_rad_s);
  // current limit: the voltage whose steady current is at the limit
  const double emf = m_.ke_V_per_rad_s * s.wheel_rad_s;
  const double i_lim = m_.driver_current_limit_A * m_.resistance_ohm;
  v = std::clamp(v, emf - i_lim, emf + i_lim);
  const double vs = m_.supply_V;
  if (v > vs || v < -vs) {
    if (limited != nullptr) *limited = true;
    v = std::clamp(v, -vs, vs);
  }
  return v;
}

AirsatPlant::Contact AirsatPlant::contact(const AirsatState& s) const {
  Contact c;
  c.on_feet = !lifted(s);
  if (!c.on_feet) return c;
  const double speed = std::hypot(s.vx, s.vy);
  if (speed > 0) {
    c.dir_x = s.vx / speed;
    c.dir_y = s.vy / speed;
  }
  c.spin = s.omega > 0 ? 1.0 : (s.omega < 0 ? -1.0 : 0.0);
  return c;
}

void AirsatPlant::derivative(const AirsatState& s, const AirsatInput& u, AirsatState& ds, AirsatOutputs* out) const {
  eval(s, u, contact(s), ds, out);
}

void AirsatPlant::eval(const AirsatState& s, const AirsatInput& u, const Contact& contact, AirsatState& ds, AirsatOutputs* out) const {
  // tank (isothermal) and the thrusters' regulator: it passes the tank pressure once below its set point
  const double tank = s.gas_kg * tank_Pa_per_kg_;
  const double supply = std::min(m_.thruster_regulator_Pa, tank);
  const NozzleFlow& nozzle = flow_at(supply);
  // thrust of the open valves in the body frame, then into the world (4.2.3, Figure 4.9)
  double fbx = 0, fby = 0, flow = 0;
  for (std::size_t j = 0; j < 4; ++j) {
    if (!u.valve_open[j]) continue;
    fbx += scale_[j] * nozzle.thrust_N * dir_x_[j];
    fby += scale_[j] * nozzle.thrust_N * dir_y_[j];
    flow += scale_[j] * nozzle.mass_flow_kg_s;
  }
  double fx = u.fx_ext_N - surface_.drag_N_per_m_s * s.vx;
  double fy = u.fy_ext_N - surface_.drag_N_per_m_s * s.vy;
  if (fbx != 0 || fby != 0) { // the rotation only when a valve is open (most of the time none is)
    const double c = std::cos(s.theta), sn = std::sin(s.theta);
    fx += c * fbx - sn * fby;
    fy += sn * fbx + c * fby;
  }
  // a tilted surface pushes down its slope: F = -m g grad h
  const double mass = mass_kg(s);
  if (tilted_) {
    const auto& G = surface_.slope_gradient_per_m;
    const double sx = surface_.slope[0] + G[0][0] * s.x + G[0][1] * s.y;
    const double sy = surface_.slope[1] + G[1][0] * s.x + G[1][1] * s.y;
    fx -= mass * m_.gravity_m_s2 * sx;
    fy -= mass * m_.gravity_m_s2 * sy;
  }
  // the bearings use gas while they lift the body, in proportion to their gauge supply below the
  // regulator (Table 3.1); once they have lost their lift their faces seal on the surface
  const bool lift = !contact.on_feet;
  if (lift) flow += m_.bearing_flow_kg_s * std::min(1.0, (tank - m_.ambient_pressure_Pa) * bearing_per_Pa_);
  if (s.gas_kg <= 0) flow = 0;

  // motor (eq. 4.2.2): V = R i + L di/dt + ke w, C_m = kc i, (I_r + I_m) dw_abs/dt = C_m - Gamma w
  bool limited = false;
  const double v = driver_voltage(s, u.driver, &limited);
  const double di = u.driver.enabled ? (v - m_.resistance_ohm * s.current_A - m_.ke_V_per_rad_s * s.wheel_rad_s) * inv_inductance_
                                     : 0.0;
  const double torque_motor = m_.kc_Nm_per_A * s.current_A;
  const double torque_wheel = torque_motor - m_.friction_Nm_per_rad_s * s.wheel_rad_s;
  // the body feels the reaction: I_b dw/dt = -C_w + disturbances
  double torque_body = -torque_wheel + u.torque_ext_Nm - surface_.drag_Nm_per_rad_s * s.omega;
  // resting on its feet: Coulomb friction opposes the motion, or holds the body up to its limit
  if (!lift) {
    const double f_max = m_.foot_friction * mass * m_.gravity_m_s2;
    if (contact.dir_x != 0 || contact.dir_y != 0) {
      fx -= f_max * contact.dir_x;
      fy -= f_max * contact.dir_y;
    } else {
      const double f = std::hypot(fx, fy);
      const double keep = f > f_max ? 1.0 - f_max / f : 0.0;
      fx *= keep;
      fy *= keep;
    }
    const double t_max = f_max * m_.foot_radius_m;
    if (contact.spin != 0) torque_body -= t_max * contact.spin;
    else torque_body = std::abs(torque_body) > t_max ? torque_body - std::copysign(t_max, torque_body) : 0.0;
  }
  const double domega = torque_body * inv_inertia_;
  const double dwheel_abs = torque_wheel * inv_wheel_inertia_;

  ds.x = s.vx;
  ds.y = s.vy;
  ds.theta = s.omega;
  ds.vx = fx / mass;
  ds.vy = fy / mass;
  ds.omega = domega;
  ds.wheel_rad_s = dwheel_abs - domega;
  ds.current_A = di;
  ds.gas_kg = -flow;
  if (out != nullptr) {
    out->tank_Pa = tank;
    out->supply_Pa = supply;
    out->motor_V = v;
    out->motor_voltage_limited = limited;
    out->motor_torque_Nm = torque_motor;
    out->fx_world_N = fx;
    out->fy_world_N = fy;
    out->gas_flow_kg_s = flow;
    out->lifted = lift;
  }
}

void AirsatPlant::advance(AirsatState& s, const AirsatInput& u, double h) const {
  if (!(h > 0)) return;
  // a disabled driver conducts no current (its bridge is open)
  if (!u.driver.enabled) s.current_A = 0;
  const int n = std::max(1, static_cast<int>(std::ceil(h / max_substep_s_ - 1e-9)));
  const double dt = h / n;
  AirsatState k1, k2, k3, k4;
  for (int i = 0; i < n; ++i) {
    // classical RK4
    const Contact c = contact(s);
    const Vec y = pack(s);
    eval(s, u, c, k1, nullptr);
    const Vec d1 = pack(k1);
    Vec t;
    for (std::size_t j = 0; j < y.size(); ++j) t[j] = y[j] + 0.5 * dt * d1[j];
    eval(unpack(t), u, c, k2, nullptr);
    const Vec d2 = pack(k2);
    for (std::size_t j = 0; j < y.size(); ++j) t[j] = y[j] + 0.5 * dt * d2[j];
    eval(unpack(t), u, c, k3, nullptr);
    const Vec d3 = pack(k3);
    for (std::size_t j = 0; j < y.size(); ++j) t[j] = y[j] + dt * d3[j];
    eval(unpack(t), u, c, k4, nullptr);
    const Vec d4 = pack(k4);
    Vec r;
    for (std::size_t j = 0; j < y.size(); ++j) r[j] = y[j] + dt / 6.0 * (d1[j] + 2 * d2[j] + 2 * d3[j] + d4[j]);
    s = unpack(r);
    if (s.gas_kg < 0) s.gas_kg = 0;
    // on its feet, a motion that friction turned back within the substep stopped in it; the body's
    // rate stops without the wheel's absolute speed changing
    if (c.on_feet) {
      if ((c.dir_x != 0 || c.dir_y != 0) && s.vx * c.dir_x + s.vy * c.dir_y <= 0) s.vx = s.vy = 0;
      if (c.spin != 0 && s.omega * c.spin <= 0) {
        s.wheel_rad_s += s.omega;
        s.omega = 0;
      }
    }
  }
}

} // namespace rig::sim
