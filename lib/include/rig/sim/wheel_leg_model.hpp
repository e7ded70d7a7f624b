#pragma once
// The wheel-legged robot's dynamics (share/rig/wheel-leg.json, the sections after the kinematics'):
// masses, the DC drives of eq. (1)-(2) with Table 3's constants, the spring joints of Table 4,
// wheel contact and friction, the boards' periods and gains, the stance and the path tracker.
// Every value is marked in the file as the paper's (table or section) or an estimate (source).
#include <array>
#include <string>

#include "rig/kin/model.hpp"

namespace rig::sim {

//! A DC motor and its gear, at the gear's output (eqs. (1)-(2)): i = (u - k w) / R, torque
//! k i - Tq w / sqrt(w^2 + w_s^2) - Bv w.
struct DcDrive {
  double k_Nm_per_A = 0;  //!< torque and back-EMF constant at the output
  double Tq_Nm = 0;       //!< static friction torque at the output
  double Bv_Nms = 0;      //!< viscous friction at the output
  double reduction = 1;   //!< motor turns per output turn (the gears Table 2 and section 2.1 give)
};

//! The boards' periods and the gains the simulator gives their loops.
struct WheelLegBoards {
  double physics_step_s = 0.001;
  double joint_period_s = 0.005;     //!< the spring-joint boards
  double hip_period_s = 0.01;        //!< the hip/wheel boards
  double main_period_s = 0.04;       //!< the main board (the tracker's period)
  double bus_latency_s = 0.01;       //!< from the main board's sending to the leg's boards' taking a reference
  double leg_bus_baud = 1e6;         //!< the leg buses' baud (sim-run wheel-leg --serve emulates them at it)
  //! The rig.design/1 each spring joint's boards take their LQI from: joint 1's (the upper joint,
  //! joint1-lqi) and joint 2's (the lower, joint2-lqi).
  std::array<std::string, 2> joint_designs;
  double hip_kp_V_per_rad = 0, hip_kd_Vs_per_rad = 0, hip_derivative_filter_s = 0;
  double wheel_kp_Vs_per_rad = 0, wheel_ki_V_per_rad = 0, wheel_feedforward_Vs_per_rad = 0;
  double wheel_counts_per_turn = 0;  //!< the wheel encoder's edges per wheel turn
};

//! Section 2.6's line and curve trackers (constants of the SimTwo model, estimates).
struct WheelLegTracker {
  double speed_mps = 0, end_speed_mps = 0;
  double line_slow_down_m = 0, arc_slow_down_m = 0, stop_tolerance_m = 0;
  double line_k_lateral = 0, line_k_heading = 0;
  double arc_k_lateral = 0, arc_td_lateral_s = 0, arc_k_heading = 0, arc_td_heading_s = 0;
  double pose_k_position_1_s = 0, pose_k_heading_1_s = 0; //!< a pose trajectory's feedback (the main board's rigfw/pose_tracker.hpp)
};

struct WheelLegModel {
  std::string name;
  kin::Model kin;                    //!< legs, wheel radius, links and ranges (kin/model.cpp)
  double mass_kg = 0;                //!< the whole robot (Table 1)
  double leg_mass_kg = 0;            //!< one leg: links, joints and both wheels
  double yaw_inertia_kgm2 = 0;       //!< about the body's vertical axis: the body as a plate, the legs at their hips
  double link_inertia_kgm2 = 0;      //!< each spring joint's link side (Table 4's J)
  double supply_V = 12, R_ohm = 0, friction_speed_rad_s = 0;
  DcDrive joint1, joint2, hip, wheel;
  double spring_K_Nm_per_rad = 0, spring_B_Nms_per_rad = 0;
  double spring_extension_max_rad = 0;
  double end_switch_margin_rad = 0; //!< the end switches close this far beyond each end of a joint's range
  unsigned encoder_counts = 16384;
  double rubber_mu = 0, omni_lateral_mu = 0, omni_rolling_mu = 0, slip_speed_mps = 0, scrub_radius_m = 0;
  double omni_behind_m = 0, omni_above_m = 0, share_depth_m = 0;
  WheelLegBoards boards;
  double stance_height_m = 0;
  WheelLegTracker tracker;
  //! The weight each leg carries (N): the least-squares shares of the whole robot's weight that
  //! balance it about the body origin (the centre of mass); equal for legs placed symmetrically.
  std::array<double, kin::leg_count> leg_load_N{};
};

//! Reads a rig.wheel-leg-model/1 document by name in share/rig or by path: the kinematics
//! (kin::parse_model) and the dynamics; a missing file exits 66, a missing or bad value 65 at its
//! file:line:col naming its JSON path.
WheelLegModel load_wheel_leg_model(const std::string& name_or_path);
//! The same from a parsed document (for tests).
WheelLegModel parse_wheel_leg_model(const io::Document& doc);

} // namespace rig::sim
