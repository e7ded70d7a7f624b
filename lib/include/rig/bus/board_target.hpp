#pragma once
// The boards of the wheel-legged robot by name, as bus-send and ota-push take them: `main` (the
// main board) and `leg<l>.joint<j>` (joint j of leg l, the paper's joint<j><l>: joint0 the hip/
// wheel board, joint1 and joint2 the spring joints), singly or by a pattern with * and ?
// ('leg*.joint0', 'leg2.*'); a parameter as TARGET.NAME ('leg*.joint0.kp').
#include <cstdint>
#include <string>
#include <vector>

namespace rig::bus {

struct BoardTarget {
  std::string name;     //!< "main" or "leg2.joint1"
  std::uint8_t address; //!< its bus address (rigfw/bus_address.hpp)
};

//! Every board a pattern names, in the order main, leg0.joint0 ... leg3.joint2; a pattern that
//! names none is a usage error that lists the names.
std::vector<BoardTarget> board_targets(const std::string& pattern);

//! A parameter's boards and its name: 'leg*.joint0.kp' -> (the hip boards, "kp"); a usage error
//! without a name after the board's.
std::pair<std::vector<BoardTarget>, std::string> parameter_targets(const std::string& spec);

} // namespace rig::bus
