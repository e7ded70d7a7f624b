// The wheel-legged robot as MJCF, written from the same model file sim-run wheel-leg reads
// (share/rig/wheel-leg.json), and stepped by MuJoCo (Debian's libmujoco) at the simulator's
// physics step with its default solver and integrator, for bench/wheel-leg-mujoco.sh to set
// beside rig's own steps per second. What the MJCF holds: a free body of the robot's mass less
// its legs; per leg a hip yaw hinge, the two spring joints (a motor-side hinge and a link hinge
// joined by a fixed tendon of Table 4's K and B), the driven rubber wheel (a cylinder) and the
// passive omni wheel behind and above it (a sphere on a ball joint, rolling every way); contacts
// between the floor and the wheels only; every drive a motor actuator with its back-EMF and
// viscous friction as joint damping. The wheels are driven at a constant voltage while the
// hips and joints hold: a run of the same length as the Table 7 line.
// usage: bench-wheel-leg-mujoco [MODEL [STEPS [MJCF_OUT]]]   prints: steps, seconds, us/step
// (the stepping's CPU time: on a shared machine the wall clock counts the other jobs too)
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "rig/kin/posture.hpp"
#include "rig/sim/wheel_leg_model.hpp"

namespace {

using rig::sim::DcDrive;
using rig::sim::WheelLegModel;

// the damping a DC drive of eqs. (1)-(2) puts on its output shaft: back-EMF and viscous friction
double drive_damping(const WheelLegModel& m, const DcDrive& d) { return d.k_Nm_per_A * d.k_Nm_per_A / m.R_ohm + d.Bv_Nms; }

// a spring joint `j` of leg `l`, `z` below its parent: the motor-side hinge (a rotor of small
// inertia, damped by its drive) and the link hinge turned to `theta`, whose body is left open for
// what hangs below it (closed by the caller)
std::string spring_joint_open(const WheelLegModel& m, const DcDrive& d, int j, int l, double z, double theta, double link_m) {
  return fmt::format(R"(
        <body name="rotor{j}_{l}" pos="0 0 {z}">
          <joint name="motor{j}_{l}" type="hinge" axis="0 1 0" damping="{damping}" ref="{theta}"/>
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-4 1e-4 1e-4"/>
        </body>
        <body name="link{j}_{l}" pos="0 0 {z}" euler="0 {theta} 0">
          <joint name="link{j}_{l}" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 {half}" mass="{kg}" diaginertia="{J} {J} {J}"/>)",
                     fmt::arg("j", j), fmt::arg("l", l), fmt::arg("z", z), fmt::arg("damping", drive_damping(m, d)),
                     fmt::arg("theta", theta), fmt::arg("half", -link_m / 2), fmt::arg("kg", m.leg_mass_kg / 4),
                     fmt::arg("J", m.link_inertia_kgm2));
}

// one leg: hip yaw, two spring joints, rubber and omni wheels at the end of the second link
std::string leg_mjcf(const WheelLegModel& m, int l, const rig::kin::LegJoints& stance) {
  const auto& k = m.kin;
  const auto& p = k.p_leg_body[static_cast<std::size_t>(l)];
  const double r = k.wheel_radius_m, wheel_kg = m.leg_mass_kg / 8;
  const std::string wheels = fmt::format(R"(
            <body name="wheel{l}" pos="0 0 {l2}">
              <joint name="wheel{l}" type="hinge" axis="0 1 0" damping="{w_d}"/>
              <geom type="cylinder" size="{r} 0.02" euler="1.5707963267948966 0 0" mass="{wheel_kg}" friction="{mu} 0.005 0.0001" contype="1" conaffinity="0"/>
            </body>
            <body name="omni{l}" pos="{ob} 0 {oa}">
              <joint name="omni{l}" type="ball" damping="1e-4"/>
              <geom type="sphere" size="{r}" mass="{wheel_kg}" friction="{omu} 0.005 0.0001" contype="1" conaffinity="0"/>
            </body>)",
                                         fmt::arg("l", l), fmt::arg("l2", -k.link2_m), fmt::arg("w_d", drive_damping(m, m.wheel)),
                                         fmt::arg("r", r), fmt::arg("wheel_kg", wheel_kg), fmt::arg("mu", m.rubber_mu),
                                         fmt::arg("omu", m.omni_lateral_mu), fmt::arg("ob", -m.omni_behind_m),
                                         fmt::arg("oa", -k.link2_m + m.omni_above_m));
  return fmt::format(R"(
      <body name="hip{l}" pos="{x} {y} 0">
        <joint name="hip{l}" type="hinge" axis="0 0 1" damping="{hip_d}"/>
        <inertial pos="0 0 0" mass="{kg}" diaginertia="1e-3 1e-3 1e-3"/>{joint1}{joint2}{wheels}
          </body>
        </body>
      </body>)",
                     fmt::arg("l", l), fmt::arg("x", p.x()), fmt::arg("y", p.y()), fmt::arg("hip_d", drive_damping(m, m.hip)),
                     fmt::arg("kg", m.leg_mass_kg / 4),
                     fmt::arg("joint1", spring_joint_open(m, m.joint1, 1, l, -k.joint1_below_hip_m, stance.theta1_rad, k.link1_m)),
                     fmt::arg("joint2", spring_joint_open(m, m.joint2, 2, l, -k.link1_m, stance.theta2_rad, k.link2_m)),
                     fmt::arg("wheels", wheels));
}

// the spring tendons of a leg: motor-side angle less link angle, Table 4's K and B
std::string leg_tendons(const WheelLegModel& m, int l) {
  std::string t;
  for (int j = 1; j <= 2; ++j)
    t += fmt::format(R"(
    <fixed name="spring{j}_{l}" stiffness="{K}" damping="{B}" springlength="0">
      <joint joint="motor{j}_{l}" coef="1"/>
      <joint joint="link{j}_{l}" coef="-1"/>
    </fixed>)",
                     fmt::arg("j", j), fmt::arg("l", l), fmt::arg("K", m.spring_K_Nm_per_rad), fmt::arg("B", m.spring_B_Nms_per_rad));
  return t;
}

std::string robot_mjcf(const WheelLegModel& m, double step_s) {
  const auto stance = rig::kin::posture_to_joints(m.kin, rig::kin::Posture{m.stance_height_m, 0, 0});
  const double body_kg = m.mass_kg - 4 * m.leg_mass_kg;
  std::string legs, tendons, actuators;
  for (int l = 0; l < 4; ++l) {
    legs += leg_mjcf(m, l, stance[static_cast<std::size_t>(l)]);
    tendons += leg_tendons(m, l);
    actuators += fmt::format(R"(
    <motor name="wheel{l}" joint="wheel{l}"/>
    <motor name="hip{l}" joint="hip{l}"/>
    <motor name="motor1_{l}" joint="motor1_{l}"/>
    <motor name="motor2_{l}" joint="motor2_{l}"/>)",
                             fmt::arg("l", l));
  }
  return fmt::format(R"(<mujoco model="wheel-leg">
  <compiler angle="radian"/>
  <option timestep="{step}"/>
  <worldbody>
    <geom name="floor" type="plane" size="50 50 0.1" contype="0" conaffinity="1"/>
    <body name="body" pos="0 0 {z}">
      <freejoint/>
      <inertial pos="0 0 0" mass="{body_kg}" diaginertia="{I} {I} {I}"/>{legs}
    </body>
  </worldbody>
  <tendon>{tendons}
  </tendon>
  <actuator>{actuators}
  </actuator>
</mujoco>
)",
                     fmt::arg("step", step_s), fmt::arg("z", m.stance_height_m + m.kin.wheel_radius_m), fmt::arg("body_kg", body_kg),
                     fmt::arg("I", m.yaw_inertia_kgm2), fmt::arg("legs", legs), fmt::arg("tendons", tendons),
                     fmt::arg("actuators", actuators));
}

} // namespace

int main(int argc, char** argv) {
  try {
    const WheelLegModel m = rig::sim::load_wheel_leg_model(argc > 1 ? argv[1] : "wheel-leg");
    const long steps = argc > 2 ? std::stol(argv[2]) : 7000;
    const std::string text = robot_mjcf(m, m.boards.physics_step_s);
    const auto path = argc > 3 ? std::filesystem::path(argv[3])
                               : std::filesystem::temp_directory_path() / fmt::format("rig-wheel-leg-{}.xml", ::getpid());
    std::ofstream(path) << text;
    char error[1000] = "";
    mjModel* mm = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (argc <= 3) std::filesystem::remove(path);
    if (mm == nullptr) {
      std::fprintf(stderr, "bench-wheel-leg-mujoco: MuJoCo refused the MJCF: %s\n", error);
      return 1;
    }
    mjData* md = mj_makeData(mm);
    // the wheels at the torque a third of the supply gives at standstill, the other drives off
    for (int l = 0; l < 4; ++l) md->ctrl[4 * l] = m.wheel.k_Nm_per_A * (m.supply_V / 3) / m.R_ohm;
    const std::clock_t t0 = std::clock();
    for (long n = 0; n < steps; ++n) mj_step(mm, md);
    const double s = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    std::printf("%ld %.6f %.3f %d %.4f\n", steps, s, 1e6 * s / static_cast<double>(steps), md->ncon, md->qpos[0]);
    mj_deleteData(md);
    mj_deleteModel(mm);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench-wheel-leg-mujoco: %s\n", e.what());
    return 1;
  }
}
