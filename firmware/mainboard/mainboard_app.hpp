#pragma once
// The main board application of the wheel-legged robot (paper sections 2.3, 2.5, 2.6; a Teensy
// 4.1 with one serial bus per leg). Each control tick it
//   1. takes the four legs' states (rigfw/leg_messages.hpp) and latches the first fault any board
//      reports: from then on the robot is stopped (every wheel 0, every board told to hold) until
//      reset() — the fault's board and code are in the telemetry;
//   2. estimates the body twist from the legs' hip angles and wheel speeds (the inverse of eqs.
//      (9)-(12), rigfw/wheel_leg_kinematics.hpp) and integrates it into a pose (odometry, the
//      default), or takes the pose the caller measured (Config::use_measured_pose);
//   3. finds the body twist to drive: the path tracker of section 2.6 (rigfw/path_tracker.hpp) on
//      a line or an arc, or a pose tracker on a timed reference (rigfw/pose_tracker.hpp), or a
//      commanded twist, or zero;
//   4. turns the twist into each leg's hip angle and wheel speed (eqs. (9)-(12) and
//      rigfw/hip_steering.hpp) and sends those, with the joint angles of the posture (height,
//      roll, pitch through the legs' inverse kinematics, rigfw/leg_posture.hpp), as references.
// The same code runs on the Teensy and, in the simulator, on the host. Units: SI, radians; the
// body frame has x forward and y left, the pose is the body origin's in the world.
#include <stdint.h>

#include "rigfw/hip_steering.hpp"
#include "rigfw/leg_messages.hpp"
#include "rigfw/leg_posture.hpp"
#include "rigfw/path_tracker.hpp"
#include "rigfw/planar_odometry.hpp"
#include "rigfw/pose_tracker.hpp"
#include "rigfw/wheel_leg_kinematics.hpp"

namespace mainboard {

using rigfw::wheel_leg_count;

//! Read-only configuration.
template <class S>
struct Config {
  //! Control period (s), the time the odometry integrates and the tracker differentiates over.
  //! Estimate: SimTwo's script period for this robot, 40 ms (P33a/SimTwo RobotTh_wo_comm/SimTwo.ini).
  S period_s = S(0.04);
  //! Hip (joint 0) axes in the body frame (m). Estimates of share/rig/wheel-leg.json: a = 0.375,
  //! b = 0.2125, signs from the paper's Table 6.
  rigfw::Vec2<S> leg_position_m[wheel_leg_count] = {{S(0.375), S(-0.2125)}, {S(0.375), S(0.2125)},
                                                    {S(-0.375), S(0.2125)}, {S(-0.375), S(-0.2125)}};
  S wheel_radius_m = S(0.05);          //!< paper, Table 2 (100 mm wheels)
  //! The legs' links. Estimates of share/rig/wheel-leg.json: joint 1 0.05 m below the hip, links
  //! 0.165 and 0.160 m, theta1 within +-1.5 rad, theta2 within [-2.26, 0] rad, knee bending to
  //! negative theta2.
  rigfw::LegLinks<S> leg_links{S(0.05), S(0.165), S(0.160), S(-1.5), S(1.5), S(-2.26), S(0), S(-1)};
  //! The posture taken at start. Estimate: z = 0.33 m, the middle of Table 1's 0.320-0.505 m
  //! robot height less the body's 0.08 m above its hips (share/rig/wheel-leg.json), level.
  rigfw::BodyPosture<S> initial_posture{S(0.33), S(0), S(0)};
  rigfw::HipSteeringConfig<S> steering;
  rigfw::PathTrackerConfig<S> tracker;
  rigfw::PoseTrackerConfig<S> pose_tracker;
  //! false (default): the pose is the board's own odometry, as on the robot. true: tick()'s
  //! measured pose is used when given (a simulator's true pose, as the SimTwo model's tracker does).
  bool use_measured_pose = false;
};

//! What the robot is asked to do.
enum class Drive : uint8_t {
  stop = 0,  //!< zero twist
  path = 1,  //!< the path tracker
  twist = 2, //!< a commanded body twist
  pose = 3,  //!< the pose tracker on a timed reference
  joints = 4, //!< the legs' references as given (a host's joint stream): no kinematics here
};

//! What the app measured and decided in its last tick (for logs and tests).
template <class S>
struct Telemetry {
  uint32_t ticks = 0;
  Drive drive = Drive::stop;
  rigfw::PlanarPose<S> pose;             //!< pose the tracker used (odometry, or the measured pose)
  rigfw::PlanarPose<S> odometry;         //!< the odometry's own pose, always kept
  rigfw::BodyTwist<S> twist_measured;    //!< body-origin twist from the wheels
  S odometry_residual_mps = S(0);        //!< residual of the eight equations (slip indicator)
  rigfw::BodyTwist<S> twist_ref;         //!< body-origin twist commanded
  rigfw::PathKind path = rigfw::PathKind::none;
  rigfw::TrackPhase phase = rigfw::TrackPhase::idle;
  S e_cross_m = S(0);                    //!< signed distance to the path or reference (> 0: left of it)
  S e_theta_rad = S(0);                  //!< reference heading minus heading
  S to_target_m = S(0);                  //!< straight distance to the path's end
  bool target_reached = false;           //!< the tracker stopped within the tolerance of the target
  bool stopped_by_fault = false;         //!< a board's fault stopped the robot (latched)
  rigfw::LegAddress fault_from;          //!< the board whose fault stopped it
  rigfw::LegFault fault = rigfw::LegFault::none;
  rigfw::BodyPosture<S> posture;         //!< the posture last taken by set_body_posture
  rigfw::PostureStatus posture_status = rigfw::PostureStatus::ok; //!< the last set_body_posture's outcome
};

template <class S>
class App {
 public:
  explicit App(const Config<S>& config) : config_(config) {
    legs_ = rigfw::leg_geometry(config_.leg_position_m, rigfw::Vec2<S>{});
    (void)set_body_posture(config_.initial_posture);
  }

  //! Follow the line from `from` to `to` (world, m); false when they coincide (the robot stops).
  bool start_line(rigfw::Vec2<S> from, rigfw::Vec2<S> to) {
    const bool ok = rigfw::path_tracker_start_line(tracker_, from, to);
    drive_ = ok ? Drive::path : Drive::stop;
    return ok;
  }

  //! Follow the arc from p0 through p1 to p2 (world, m); false when collinear (the robot stops).
  bool start_arc(rigfw::Vec2<S> p0, rigfw::Vec2<S> p1, rigfw::Vec2<S> p2) {
    const bool ok = rigfw::path_tracker_start_arc(tracker_, p0, p1, p2);
    drive_ = ok ? Drive::path : Drive::stop;
    return ok;
  }

  //! Drive the body-origin twist (body frame: v, vn in m/s, omega in rad/s) until told otherwise.
  void start_twist(const rigfw::BodyTwist<S>& twist_origin) {
    twist_cmd_ = twist_origin;
    drive_ = Drive::twist;
  }

  //! Track a timed pose reference (a trajectory); call before each tick with that tick's reference.
  void track_pose(const rigfw::PoseReference<S>& ref) {
    pose_ref_ = ref;
    drive_ = Drive::pose;
  }

  //! Drive each leg's references as given: its hip's steer (rad) and its wheel's rim speed (m/s)
  //! until told otherwise; the spring joints' posture is set_posture's.
  void drive_joints(const S (&steer_rad)[wheel_leg_count], const S (&rim_mps)[wheel_leg_count]) {
    for (int l = 0; l < wheel_leg_count; ++l) joint_steer_[l] = steer_rad[l], joint_rim_[l] = rim_mps[l];
    drive_ = Drive::joints;
  }

  //! Spring joint `joint` (1 upper, 2 lower) of leg `leg` held at `theta_rad` from now on (its
  //! posture's reference); false for another joint.
  bool set_joint_position(uint8_t leg, uint8_t joint, S theta_rad) {
    if (leg >= wheel_leg_count || joint < 1 || joint > 2) return false;
    posture_[leg][joint - 1] = theta_rad;
    return true;
  }

  //! Zero twist: the wheels stop, the hips hold.
  void stop() { drive_ = Drive::stop; }

  //! The body's height and attitude, through the legs' inverse kinematics (rigfw/leg_posture.hpp).
  //! A posture the legs cannot take is refused (the result says which leg and why) and the joints
  //! keep their references.
  rigfw::PostureResult<S> set_body_posture(const rigfw::BodyPosture<S>& posture) {
    S joints[wheel_leg_count][2];
    const rigfw::PostureResult<S> r =
        rigfw::posture_to_joints(config_.leg_position_m, config_.wheel_radius_m, config_.leg_links, posture, joints);
    tel_.posture_status = r.status;
    if (r.status == rigfw::PostureStatus::ok) {
      tel_.posture = posture;
      set_posture(joints);
    }
    return r;
  }

  //! Each leg's non-rigid joint angles directly (rad): joint_rad[leg][0] upper, [1] lower.
  void set_posture(const S (&joint_rad)[wheel_leg_count][2]) {
    for (int l = 0; l < wheel_leg_count; ++l)
      for (int j = 0; j < 2; ++j) posture_[l][j] = joint_rad[l][j];
  }

  //! Where the odometry starts (world pose of the body origin).
  void set_pose(const rigfw::PlanarPose<S>& pose) { tel_.odometry = tel_.pose = pose; }

  //! Clears a latched fault stop (the boards must be reset too); the robot stays stopped.
  void reset() {
    tel_.stopped_by_fault = false;
    tel_.fault = rigfw::LegFault::none;
    tel_.fault_from = {};
    drive_ = Drive::stop;
  }

  //! One control tick: the legs' states in, the legs' references out. `measured_pose` may be null;
  //! it is used only with Config::use_measured_pose.
  void tick(const rigfw::LegState<S> (&legs)[wheel_leg_count], const rigfw::PlanarPose<S>* measured_pose,
            rigfw::LegReference<S> (&out)[wheel_leg_count]) {
    ++tel_.ticks;
    check_faults(legs);
    estimate_pose(legs, measured_pose);
    tel_.twist_ref = command();
    tel_.drive = drive_;
    send(legs, out);
  }

  [[nodiscard]] const Telemetry<S>& telemetry() const { return tel_; }
  [[nodiscard]] const Config<S>& config() const { return config_; }

 private:
  // the first board with a fault, or in its emergency state, latches the stop
  void check_faults(const rigfw::LegState<S> (&legs)[wheel_leg_count]) {
    if (tel_.stopped_by_fault) return;
    for (uint8_t l = 0; l < wheel_leg_count; ++l) {
      const rigfw::LegState<S>& leg = legs[l];
      if (latch(leg.hip.fault, leg.hip.state, {l, rigfw::hip_board})) return;
      for (uint8_t j = 0; j < 2; ++j)
        if (latch(leg.joint[j].fault, leg.joint[j].state, {l, static_cast<uint8_t>(j + 1)})) return;
    }
  }

  bool latch(rigfw::LegFault fault, rigfw::BoardState state, rigfw::LegAddress from) {
    if (fault == rigfw::LegFault::none && state != rigfw::BoardState::emergency) return false;
    tel_.stopped_by_fault = true;
    tel_.fault = fault;
    tel_.fault_from = from;
    return true;
  }

  // odometry from the wheels (the twist held over the period), or the measured pose
  void estimate_pose(const rigfw::LegState<S> (&legs)[wheel_leg_count], const rigfw::PlanarPose<S>* measured) {
    rigfw::WheelSteer<S> wheels[wheel_leg_count];
    for (int l = 0; l < wheel_leg_count; ++l)
      wheels[l] = {legs[l].hip.hip_rad, legs[l].hip.wheel_rad_s * config_.wheel_radius_m};
    tel_.twist_measured = rigfw::twist_from_wheels(legs_, wheels, tel_.odometry_residual_mps);
    rigfw::integrate_twist(tel_.odometry, tel_.twist_measured, config_.period_s);
    tel_.pose = config_.use_measured_pose && measured ? *measured : tel_.odometry;
  }

  // the twist to drive now
  rigfw::BodyTwist<S> command() {
    if (tel_.stopped_by_fault) return {};
    tel_.path = tracker_.kind;
    if (drive_ == Drive::twist) return twist_cmd_;
    if (drive_ == Drive::joints) {
      // the twist the given wheels stand for (eqs. (9)-(12) solved back), for the telemetry
      rigfw::WheelSteer<S> wheels[wheel_leg_count];
      for (int l = 0; l < wheel_leg_count; ++l) wheels[l] = {joint_steer_[l], joint_rim_[l]};
      S residual = S(0);
      return rigfw::twist_from_wheels(legs_, wheels, residual);
    }
    if (drive_ == Drive::pose) {
      const rigfw::PoseTrackerOutput<S> p = rigfw::pose_tracker_step(config_.pose_tracker, pose_ref_, tel_.pose);
      tel_.e_cross_m = p.e_cross_m;
      tel_.e_theta_rad = p.e_theta_rad;
      return p.twist;
    }
    if (drive_ != Drive::path) return {};
    const rigfw::PathTrackerOutput<S> t = rigfw::path_tracker_step(config_.tracker, tracker_, tel_.pose, config_.period_s);
    tel_.phase = tracker_.phase;
    tel_.e_cross_m = t.error.e_cross_m;
    tel_.e_theta_rad = t.e_theta_rad;
    tel_.to_target_m = t.error.to_target_m;
    tel_.target_reached = tracker_.phase == rigfw::TrackPhase::reached;
    return t.twist;
  }

  // eqs. (9)-(12) per leg, each hip turned the nearer way; a fault stop holds every board
  void send(const rigfw::LegState<S> (&legs)[wheel_leg_count], rigfw::LegReference<S> (&out)[wheel_leg_count]) {
    const rigfw::LegMode mode = tel_.stopped_by_fault ? rigfw::LegMode::hold : rigfw::LegMode::run;
    for (uint8_t l = 0; l < wheel_leg_count; ++l) {
      if (!hip_primed_) hip_ref_[l] = legs[l].hip.hip_rad;
      const rigfw::Vec2<S> v = rigfw::contact_velocity(config_.leg_position_m[l], tel_.twist_ref, rigfw::Vec2<S>{});
      const rigfw::WheelSteer<S> w = drive_ == Drive::joints && !tel_.stopped_by_fault
                                         ? rigfw::WheelSteer<S>{joint_steer_[l], joint_rim_[l]}
                                         : rigfw::steer_near(config_.steering, hip_ref_[l], rigfw::wheel_steer(v));
      hip_ref_[l] = w.steer_rad;
      out[l].hip = {{l, rigfw::hip_board}, mode, w.steer_rad, tel_.stopped_by_fault ? S(0) : w.rim_mps / config_.wheel_radius_m};
      for (uint8_t j = 0; j < 2; ++j)
        out[l].joint[j] = {{l, static_cast<uint8_t>(j + 1)}, mode, posture_[l][j], S(0)};
    }
    hip_primed_ = true;
  }

  Config<S> config_;
  rigfw::LegGeometry<S> legs_;
  rigfw::PathTrackerState<S> tracker_;
  Drive drive_ = Drive::stop;
  rigfw::BodyTwist<S> twist_cmd_;
  rigfw::PoseReference<S> pose_ref_;
  S posture_[wheel_leg_count][2] = {};
  S hip_ref_[wheel_leg_count] = {};
  S joint_steer_[wheel_leg_count] = {}, joint_rim_[wheel_leg_count] = {};
  bool hip_primed_ = false;
  Telemetry<S> tel_;
};

} // namespace mainboard
