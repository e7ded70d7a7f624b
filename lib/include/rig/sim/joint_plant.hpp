#pragma once
// The free link on its spring joint (paper section 3), about the spring's rest angle:
//   J dw/dt = -k theta - B w - f_c sgn(w),   dtheta/dt = w,
// with Coulomb friction f_c: at rest the link stays (sticks) while |k theta| <= f_c. Gravity is
// left out (the rig's axis is taken as vertical, or gravity as balanced at the rest angle).
#include <cstdint>

#include "rig/sim/joint_model.hpp"

namespace rig::sim {

struct JointState {
  double angle_rad = 0;    //!< theta, from the spring's rest angle
  double rate_rad_s = 0;   //!< w
  bool stuck = false;      //!< at rest and held by friction: it stays so
  std::int64_t stops = 0;  //!< times the link came to rest (then turned back or stuck)
};

//! The joint's torques at a state (N m): spring, damper, friction.
struct JointTorques {
  double spring_Nm = 0, damper_Nm = 0, friction_Nm = 0;
};

class JointPlant {
 public:
  explicit JointPlant(const JointModel& m);

  //! The torques on the link at `s` (friction while it slides, or what holds it while stuck).
  [[nodiscard]] JointTorques torques(const JointState& s) const;
  //! Advances by `h_s` with RK4; where the rate passes zero the step is split there (found by
  //! bisection), and the link then sticks or slides back: no step integrates across the jump.
  void advance(JointState& s, double h_s) const;
  //! True when friction holds the link at rest at `angle_rad`.
  [[nodiscard]] bool holds(double angle_rad) const;

 private:
  // one RK4 step of h with the friction's sign d fixed
  void rk4(double& th, double& w, double d, double h) const;
  double k_, b_, fc_, inv_j_;
};

} // namespace rig::sim
