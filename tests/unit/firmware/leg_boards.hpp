#pragma once
// For the tests of the leg buses (leg_bus_test.cpp, main_board_test.cpp): a leg's emulated boards
// (righost/emulated_leg_boards.hpp) with the factory parameters the tests need, booted.
#include <cstdint>

#include "righost/emulated_leg_boards.hpp"

namespace leg_bus_test {

using righost::UsClock;

struct JointBoard : righost::EmulatedJointBoard<float> {
  JointBoard(righal::Serial& bus_line, std::uint8_t leg, std::uint8_t j) : EmulatedJointBoard(bus_line, leg, j) {
    // the upper joint's design (share/rig/joint1-lqi.json at 200 Hz), so a running joint drives its motor
    (void)params.assign(joint::Param::k_theta_j, -153.2865f);
    (void)params.assign(joint::Param::k_omega_j, 4.220591f);
    (void)params.assign(joint::Param::k_theta_m, 413.76083f);
    (void)params.assign(joint::Param::k_integral, -1010.9695f);
    boot(static_cast<std::uint16_t>(0x100u + 16u * leg + j));
  }
};

struct HipBoard : righost::EmulatedHipBoard<float> {
  HipBoard(righal::Serial& bus_line, std::uint8_t leg) : EmulatedHipBoard(bus_line, leg) { boot(static_cast<std::uint16_t>(0x200u + leg)); }
};

} // namespace leg_bus_test
