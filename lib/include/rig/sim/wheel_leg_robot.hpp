#pragma once
// The wheel-legged robot's boards as a whole, emulated against the simulated plant: the main
// board (firmware/mainboard/main_board.hpp: the host's USB line, routing, the host watchdog, the
// app, the four leg-bus masters), four half-duplex leg buses at the model's baud
// (righost/half_duplex_bus.hpp) and the twelve leg boards (righost/emulated_leg_boards.hpp), each
// with its link, parameters and emulated flash, in float as on the robot. What sim-run wheel-leg
// --serve runs behind its port; a test drives it in-process. The boards and buses run every 10 us
// of emulated time, the plant (rig/sim/wheel_leg_plant.hpp) in steps of the model's physics step.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rig/sim/loop.hpp"
#include "rig/sim/wheel_leg_model.hpp"

namespace rig::sim {

//! What the robot's main board has counted.
struct WheelLegRobotCounts {
  std::uint64_t host_frames = 0, bad_host_frames = 0, routed = 0, watchdog_stops = 0;
  std::uint64_t stream_late_rows = 0; //!< the last timed stream's rows that came after their time
  double bus_utilization[4] = {};
};

class WheelLegRobot {
 public:
  //! The robot standing in its stance at the pose (x0, y0, theta0), every board booted and idle,
  //! the boards' factory parameters from the model (the joints' gains from its LQI designs, the
  //! hip's and wheel's loops). A parameter the boards' description refuses is a data error.
  WheelLegRobot(const WheelLegModel& m, double x0_m, double y0_m, double theta0_rad);
  ~WheelLegRobot();
  WheelLegRobot(const WheelLegRobot&) = delete;
  WheelLegRobot& operator=(const WheelLegRobot&) = delete;

  //! The emulator's flag (sim-run --self-test-fails): a leg board booting one of `versions` on
  //! trial finds its sensors silent, so its self-test fails and its next boot reverts it.
  void fail_self_test_of(const std::vector<std::string>& versions);

  //! One physics step: the boards and buses over it, then the plant.
  void step();
  //! Emulated time since power-up.
  [[nodiscard]] double time_s() const;
  [[nodiscard]] double step_s() const;

  //! Bytes from the host on the main board's USB line.
  void from_host(std::string_view bytes);
  //! What the main board has written to the host since the last call.
  std::string to_host();
  //! Nothing can change the robot before the host's next bytes: the main board's twist stream
  //! wants a row the host has not sent, or the robot has stood stopped with the host silent for
  //! half a second, and no leg board is busy on its own (its flash stalling it, a reboot's swap,
  //! a self-test). An unpaced emulation waits for the host then (emulated time stands still).
  [[nodiscard]] bool waits_for_host() const;

  //! The log's columns (t first) and a row of them now.
  [[nodiscard]] std::vector<ColumnName> columns() const;
  void row(std::vector<double>& values) const;

  [[nodiscard]] double x_m() const;
  [[nodiscard]] double y_m() const;
  [[nodiscard]] double theta_rad() const;
  [[nodiscard]] WheelLegRobotCounts counts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace rig::sim
