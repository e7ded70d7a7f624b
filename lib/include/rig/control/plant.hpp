#pragma once
// Plants by name or document: the Airsat double integrator, the wheel-legged robot's
// non-rigid joint, or any A, B, C given as matrices.
#include <optional>
#include <string>

#include "rig/control/lti.hpp"

namespace rig::io {
class Node;
}

namespace rig::control {

//! A continuous plant and where it came from.
struct Plant {
  std::string name;   //!< "airsat", "joint", or the name the document gives
  StateSpace model;   //!< continuous time; states, inputs and outputs named
};

//! The Airsat 3-DOF body (thesis section 4.2.4, Appendix A lines 231-245): states x, y, theta,
//! vx, vy, omega (world frame); inputs Fx, Fy (world frame, N) and tau (N m); outputs x, y, theta.
StateSpace airsat_model(double mass_kg, double inertia_kgm2);
//! The "body" of a rig.airsat-model/1 document (mass_kg, inertia_kgm2 > 0; frame_x_m, frame_y_m),
//! read here for the plant and for the simulator's model alike.
struct AirsatBody {
  double mass_kg, inertia_kgm2;
};
AirsatBody read_airsat_body(const io::Node& body);
//! Refuses a top-level key a rig.airsat-model/1 document does not have (its sections: the body,
//! read here, and the simulator's), for both readers of the document.
void check_airsat_model_sections(const io::Node& root);

//! The non-rigid joint of the wheel-legged robot (paper section 2.4, Tables 3 and 4).
struct JointParameters {
  double R_ohm, k_Nm_per_sqrtW, Bv_Nms;  //!< motor: resistance, motor constant, viscous friction
  double K_Nm_per_rad, B_Nms_per_rad, J_kgm2; //!< joint: spring, damper, link inertia
};
StateSpace joint_model(const JointParameters& p);

//! A rig.lti/1 model: A, B, optional C (default: all states) and D, the names of its states,
//! inputs and outputs (default x0.., u0.., y0..) and, for a discrete model, dt. Its writer is
//! lqi-gains c2d (commands.cpp).
struct LtiModel {
  StateSpace model;
  std::optional<double> dt_s;
};
LtiModel read_lti(const io::Node& obj);

//! A plant from a model document (rig.airsat-model/1, rig.joint-model/1, the former rig.model/1
//! named airsat or joint, or a rig.lti/1 or bare document with A, B, C), found by name in
//! share/rig or by path.
Plant load_plant(const std::string& name_or_path);
//! A plant from a JSON value of a design document: a name/path string, or an object with A, B, C.
Plant plant_from_json(const io::Node& value);

} // namespace rig::control
