#pragma once
// The single-joint spring rig of the wheel-legged robot paper, section 3 (share/rig/joint-rig.json):
// one non-actuated spring joint between a fixed link and a free one, pulled to an angle and
// released. Every value is marked in the file as the paper's, an estimate or fitted.
#include <string>

#include "rig/io/json.hpp"

namespace rig::sim {

struct JointModel {
  std::string name;
  double stiffness_Nm_per_rad = 0; //!< k (section 3 prints N/m: the joint is rotary)
  double damping_Nms_per_rad = 0;  //!< B_v of the rotary damper
  double friction_Nm = 0;          //!< f_c, Coulomb friction torque of the joint
  double link_mass_kg = 0;         //!< the free link's mass
  double radius_of_gyration_m = 0; //!< of the free link about the joint axis (fitted)
  double release_angle_rad = 0;    //!< the angle from the spring's rest the link is pulled to
  double sample_period_s = 0;      //!< the log's period (one row per sample)
  double duration_s = 0;           //!< how long a run lasts by default
  double travel_rad = 0;           //!< the spring's travel: beyond it the run has left the model
  double paper_settle_time_s = 0;  //!< section 3: settling time (2 % band)
  double paper_rise_time_s = 0;    //!< section 3: 98 % rise time
  //! J = m r^2, the link's inertia about the joint axis.
  [[nodiscard]] double inertia_kgm2() const { return link_mass_kg * radius_of_gyration_m * radius_of_gyration_m; }
};

//! Reads a joint rig (schema rig.joint-rig/1) by name in share/rig or by path; a missing file
//! exits 66, a bad value 65 naming its JSON path.
JointModel load_joint_model(const std::string& name_or_path);
//! Reads a rig document already loaded (sim-run applies its --set overrides first).
JointModel parse_joint_model(const io::Document& doc);

} // namespace rig::sim
