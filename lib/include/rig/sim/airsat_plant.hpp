#pragma once
// The Airsat plant's continuous dynamics (thesis 4.2): planar rigid body, four valve-fed thruster
// pairs, the gas tank behind two regulators feeding them and the air bearings (3.1.3-3.1.6), and
// the reaction wheel on a DC motor (eq. 4.2.2) behind its speed-controlled driver. The body's mass
// falls with the gas used; once the bearings lose their lift it rests on its feet, with Coulomb
// friction. step(const Model&, State&, ...) style: the model is read-only.
#include <algorithm>
#include <array>

#include "rig/sim/airsat_model.hpp"
#include "rig/sim/nozzle.hpp"

namespace rig::sim {

//! Everything that changes continuously.
struct AirsatState {
  double x = 0, y = 0, theta = 0;    //!< pose, world frame (m, rad)
  double vx = 0, vy = 0, omega = 0;  //!< twist, world frame (m/s, rad/s)
  double wheel_rad_s = 0;            //!< wheel speed relative to the body
  double current_A = 0;              //!< motor current
  double gas_kg = 0;                 //!< air left in the tank
  static constexpr int size = 9;
};

//! Per-valve imperfections (scenario): thrust scale 1 + asymmetry, direction turned by misalignment.
struct ThrusterErrors {
  std::array<double, 4> asymmetry{};        //!< relative thrust error of each valve's pair
  std::array<double, 4> misalignment_rad{}; //!< direction error of each valve's pair
};

//! The surface: viscous drag and a tilt; slope (dh/dx, dh/dy) = slope + slope_gradient * p.
struct Surface {
  double drag_N_per_m_s = 0, drag_Nm_per_rad_s = 0;
  std::array<double, 2> slope{};
  std::array<std::array<double, 2>, 2> slope_gradient_per_m{};
};

//! The driver's output stage for a segment: off (ENABLE low) or regulating toward `set_rad_s`.
struct DriverInput {
  bool enabled = false;
  double set_rad_s = 0; //!< signed set speed, relative to the body
  bool min_speed = false; //!< the set value is below the driver's minimum command (7.2.1)
};

//! Inputs held constant over one integration segment.
struct AirsatInput {
  std::array<bool, 4> valve_open{}; //!< +x, -x, +y, -y
  DriverInput driver;
  double fx_ext_N = 0, fy_ext_N = 0, torque_ext_Nm = 0; //!< disturbances, world frame
};

//! Quantities derived from the state and input (for logs and sensors).
struct AirsatOutputs {
  double tank_Pa = 0, supply_Pa = 0;
  double motor_V = 0, motor_torque_Nm = 0;
  bool motor_voltage_limited = false;
  double fx_world_N = 0, fy_world_N = 0; //!< total force on the body
  double gas_flow_kg_s = 0;
  bool lifted = false; //!< the bearings carry the body
};

//! The plant: model, surface and thruster errors are fixed for a run.
class AirsatPlant {
 public:
  AirsatPlant(const AirsatModel& model, const Surface& surface, const ThrusterErrors& errors);

  //! Time derivative of the state; `out`, if given, receives the derived quantities.
  void derivative(const AirsatState& s, const AirsatInput& u, AirsatState& ds, AirsatOutputs* out = nullptr) const;
  //! Advances the state by `h_s` with classical RK4, in substeps no longer than 1.25 times the
  //! motor's electrical time constant L/R (the stiff part).
  void advance(AirsatState& s, const AirsatInput& u, double h_s) const;
  //! The armature voltage the driver applies at this state.
  [[nodiscard]] double driver_voltage(const AirsatState& s, const DriverInput& d, bool* limited = nullptr) const;
  //! Full tank at the model's pressure.
  [[nodiscard]] double full_tank_kg() const;
  //! Thrust of one nozzle at the regulator's nominal pressure (the board's constant).
  [[nodiscard]] double nominal_nozzle_thrust_N() const;
  //! Angular momentum of body plus wheel about the vertical axis (kg m^2/s).
  [[nodiscard]] double angular_momentum(const AirsatState& s) const;
  //! The body's mass: the model's (with a full tank) less the gas used.
  [[nodiscard]] double mass_kg(const AirsatState& s) const { return dry_mass_ + std::max(0.0, s.gas_kg); }
  //! The bearings' load capacity at this tank pressure carries the body's weight.
  [[nodiscard]] bool lifted(const AirsatState& s) const;
  //! Gas above the amount at which the bearings lose their lift (what the flow can still use).
  [[nodiscard]] double usable_gas_kg(const AirsatState& s) const;
  [[nodiscard]] const AirsatModel& model() const { return m_; }

 private:
  // resting on the feet: the directions friction acts in, held over an RK4 substep (a sign that
  // flipped between the stages would cancel in RK4's sum and never stop the body)
  struct Contact {
    bool on_feet = false;
    double dir_x = 0, dir_y = 0, spin = 0; //!< unit direction of motion and sign of rotation; 0: at rest
  };
  [[nodiscard]] Contact contact(const AirsatState& s) const;
  void eval(const AirsatState& s, const AirsatInput& u, const Contact& c, AirsatState& ds, AirsatOutputs* out) const;
  const NozzleFlow& flow_at(double p_Pa) const;
  AirsatModel m_;
  Surface surface_;
  ThrusterErrors errors_;
  NozzleGas gas_;
  double max_substep_s_;
  double dry_mass_ = 0, inv_inertia_ = 0, inv_wheel_inertia_ = 0, inv_inductance_ = 0;
  double tank_Pa_per_kg_ = 0, bearing_per_Pa_ = 0, lift_N_per_Pa_ = 0, lift_gas_kg_ = 0;
  bool tilted_ = false;
  std::array<double, 4> dir_x_{}, dir_y_{}, scale_{};
  mutable double cached_p_ = -1;
  mutable NozzleFlow cached_flow_;
};

} // namespace rig::sim
