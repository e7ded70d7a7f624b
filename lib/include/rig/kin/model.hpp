#pragma once
// The wheel-legged robot's model (share/rig/wheel-leg.json): leg positions, wheel, hip and leg data.
#include <array>
#include <string>

#include <Eigen/Core>

namespace rig::io {
struct Document;
}

namespace rig::kin {

//! Number of legs; legs are numbered l = 0..3 as in the paper's Table 6.
inline constexpr int leg_count = 4;

//! Read-only data of the robot that the kinematics needs (paper section 2.5, Tables 1, 2, 6).
struct Model {
  std::array<Eigen::Vector2d, leg_count> p_leg_body{}; //!< hip (joint 0) axis of each leg in the body frame, m
  double wheel_radius_m = 0;        //!< wheel radius
  double wheel_gear_ratio = 0;      //!< wheel motor shaft turns per wheel turn
  double wheel_max_speed_mps = 0;   //!< largest wheel rim speed a drive can give
  double hip_belt_ratio = 0;        //!< hip belt reduction (section 2.1)
  double hip_gear_ratio = 0;        //!< hip motor gearbox
  double steer_min_rad = 0;         //!< hip mechanical range, lower end
  double steer_max_rad = 0;         //!< hip mechanical range, upper end
  double steer_rate_max_rad_s = 0;  //!< fastest the hip turns
  double joint1_below_hip_m = 0;    //!< joint 1 axis below the hip point, along the hip axis
  double link1_m = 0;               //!< joint 1 to joint 2
  double link2_m = 0;               //!< joint 2 to the wheel axle
  double theta1_min_rad = 0, theta1_max_rad = 0; //!< joint 1 range (0 = link 1 straight down)
  double theta2_min_rad = 0, theta2_max_rad = 0; //!< joint 2 range (0 = leg straight)
  double knee_sign = -1;            //!< sign of theta2 when the knee bends
};

//! Reads and checks a rig.wheel-leg-model/1 document (or the former rig.model/1); a missing, bad
//! or unknown field is a data error naming it.
Model parse_model(const io::Document& doc);
//! Finds a model by name or path (io::find_data) and reads it.
Model load_model(const std::string& name_or_path);

} // namespace rig::kin
