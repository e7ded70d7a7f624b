// The robot's boards by name and pattern (rig/bus/board_target.hpp).
#include "rig/bus/board_target.hpp"

#include <fnmatch.h>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rigfw/bus_address.hpp"

namespace rig::bus {

namespace {
std::vector<BoardTarget> every_board() {
  std::vector<BoardTarget> all{{"main", rigfw::main_board_address}};
  for (std::uint8_t l = 0; l < rigfw::leg_bus_count; ++l)
    for (std::uint8_t j = 0; j < 3; ++j) all.push_back({fmt::format("leg{}.joint{}", l, j), rigfw::leg_board_address(l, j)});
  return all;
}
} // namespace

std::vector<BoardTarget> board_targets(const std::string& pattern) {
  std::vector<BoardTarget> found;
  for (auto& b : every_board())
    if (fnmatch(pattern.c_str(), b.name.c_str(), 0) == 0) found.push_back(std::move(b));
  if (found.empty())
    fail_usage(fmt::format("'{}' names no board: expected main or leg<0-3>.joint<0-2>, or a pattern of them with * and ? (leg*.joint0)", pattern));
  return found;
}

std::pair<std::vector<BoardTarget>, std::string> parameter_targets(const std::string& spec) {
  // the board's part is main or leg<l>.joint<j>: its name follows the dot after it
  const std::size_t first = spec.find('.');
  const std::size_t cut = spec.rfind("main", 0) == 0 ? first : (first == std::string::npos ? first : spec.find('.', first + 1));
  if (cut == std::string::npos || cut + 1 >= spec.size())
    fail_usage(fmt::format("'{}': expected BOARD.PARAMETER (leg0.joint1.k_theta_j, 'leg*.joint0.kp')", spec));
  return {board_targets(spec.substr(0, cut)), spec.substr(cut + 1)};
}

} // namespace rig::bus
