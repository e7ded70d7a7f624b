#pragma once
// The wheel-legged robot's physics (paper sections 2.1-2.5; share/rig/wheel-leg.json):
// - the body a planar rigid body (x, y, yaw and their rates) driven by the wheels' contact forces,
//   each acting at its leg's hip point (the wheel axle on the hip axis, as section 2.5 keeps it);
//   height, roll and pitch follow from the legs' posture (quasi-static, for the log);
// - each leg's weight (the least-squares share of the robot's) carried by its rubber wheel, or by
//   its omni wheel when the posture brings that one lower: the two share it by a smooth maximum
//   of their depths below the hip, so friction limits come from these normal forces;
// - per leg four DC drives of eqs. (1)-(2), quasi-static (no rotor inertia is given): the rigid
//   hip yaw joint against the scrub of its wheel, the driven rubber wheel against its contact
//   force, and the two spring joints' motors against their springs K and dampers B (Table 4),
//   each spring driving a link of inertia J; the passive omni wheel rolls forward against rolling
//   resistance and slides sideways on its rollers;
// - smooth friction everywhere (static friction Tq w / sqrt(w^2 + w_s^2), contact slip s as
//   mu N s / sqrt(s^2 + s0^2)), so that RK4 integrates it and the energy books balance.
// The joints carry no torque from the body's weight (the legs are stiff in their plane): a
// simplification the model states, so the spring joints move under their motors alone.
#include <array>

#include "rig/sim/wheel_leg_model.hpp"

namespace rig::sim {

inline constexpr int wheel_leg_joints = 2; //!< the two spring joints of a leg (joint 1 upper, joint 2 lower)

//! One spring joint: motor side angle and the link's angle and rate (rad, rad/s).
struct SpringJointState {
  double theta_m_rad = 0, theta_j_rad = 0, omega_j_rad_s = 0;
};

//! What the integrator advances.
struct WheelLegState {
  double x_m = 0, y_m = 0, theta_rad = 0;       //!< body pose in the world
  double vx_mps = 0, vy_mps = 0, omega_rad_s = 0; //!< body velocity in the world
  std::array<double, kin::leg_count> hip_rad{};   //!< theta0 of each leg (the wheel's heading in the body)
  std::array<double, kin::leg_count> wheel_rad{}; //!< how far each rubber wheel has turned
  std::array<std::array<SpringJointState, wheel_leg_joints>, kin::leg_count> joints{};
  //! energy books (J): put in by the motors and pushes, and lost to copper, friction (motor
  //! static and viscous), the springs' dampers and the wheels' slip (and scrub)
  double electrical_J = 0, push_J = 0, copper_J = 0, friction_J = 0, damping_J = 0, slip_J = 0;
  //! not integrated: each leg's drives' speeds (wheel, hip, joint 1, joint 2) as last solved, where
  //! the next step's root search starts
  std::array<std::array<double, 4>, kin::leg_count> drive_speed{};
};

//! The voltages the boards apply (V) and whether each driver is enabled (off: no current).
struct WheelLegInputs {
  struct Leg {
    double hip_V = 0, wheel_V = 0;
    std::array<double, wheel_leg_joints> joint_V{};
    bool hip_on = false, wheel_on = false;
    std::array<bool, wheel_leg_joints> joint_on{};
  };
  std::array<Leg, kin::leg_count> legs{};
  double push_x_N = 0, push_y_N = 0, push_Nm = 0;   //!< an outside force on the body (world frame) and torque
  std::array<std::array<double, wheel_leg_joints>, kin::leg_count> joint_load_Nm{}; //!< outside torque on each link
};

//! What the physics gives at a state, besides the rates: for the log and the boards' sensors.
struct WheelLegOutputs {
  struct Drive {
    double speed_rad_s = 0, current_A = 0;
  };
  struct Leg {
    Drive hip, wheel;
    std::array<Drive, wheel_leg_joints> joint{};
    double rim_mps = 0;              //!< the rubber wheel's rim speed
    double rubber_N = 0, omni_N = 0; //!< normal forces
    double slip_mps = 0;             //!< the rubber wheel's slip speed over the ground
    double fx_N = 0, fy_N = 0;       //!< the ground's force on the leg (world frame)
  };
  std::array<Leg, kin::leg_count> legs{};
};

//! The robot's height, roll and pitch from its legs' posture (quasi-static).
struct WheelLegPosture {
  double z_m = 0, roll_rad = 0, pitch_rad = 0;
};

class WheelLegPlant {
 public:
  explicit WheelLegPlant(const WheelLegModel& m);

  //! Advances `s` by `h_s` (one RK4 step; the inputs held over it).
  void advance(WheelLegState& s, const WheelLegInputs& u, double h_s) const;
  //! The drives' speeds and currents, the wheels' loads and forces at `s` under `u`.
  [[nodiscard]] WheelLegOutputs outputs(const WheelLegState& s, const WheelLegInputs& u) const;
  //! Kinetic energy (J): the body's translation and yaw, and the links of the spring joints.
  [[nodiscard]] double kinetic_J(const WheelLegState& s) const;
  //! Energy stored in the springs (J).
  [[nodiscard]] double spring_J(const WheelLegState& s) const;
  //! Height, roll and pitch that the legs' link angles give.
  [[nodiscard]] WheelLegPosture posture(const WheelLegState& s) const;
  //! A leg's share of its weight on the omni wheel, in [0, 1], from its link angles.
  [[nodiscard]] double omni_share(const std::array<SpringJointState, wheel_leg_joints>& leg) const;
  [[nodiscard]] const WheelLegModel& model() const { return m_; }

 private:
  // the state's rates under `u` (and, when asked, what the physics gives on the way)
  void rates(const WheelLegState& s, const WheelLegInputs& u, WheelLegState& d, WheelLegOutputs* out) const;
  const WheelLegModel& m_;

  // the last solve of each hip and spring-joint drive, kept with what it was solved from (voltage,
  // driver on, the load's terms, the search's start) and reused while that is bitwise the same:
  // a joint holding its posture or a hip not steering gives the same speed and power without its
  // search. The same for each leg's omni share and its link angles, and the cosine and sine of
  // its hip angle. The model, held by reference, is taken not to change under the plant; and a
  // plant, const as it is, is not to be stepped from two threads at once.
  struct Solved {
    std::array<double, 5> from;
    double w, current_A, electrical_W, copper_W, friction_W, scrub_Nm;
  };
  struct OmniShare {
    double theta1_rad, theta2_rad, share;
  };
  mutable std::array<Solved, kin::leg_count> hip_solved_;
  mutable std::array<Solved, kin::leg_count * wheel_leg_joints> joint_solved_;
  struct HipAngle {
    double rad, cos, sin;
  };
  mutable std::array<OmniShare, kin::leg_count> omni_solved_;
  mutable std::array<HipAngle, kin::leg_count> hip_angle_;
};

} // namespace rig::sim
