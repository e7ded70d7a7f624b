#pragma once
// sim-run wheel-leg --serve: the emulated wheel-legged robot (rig/sim/wheel_leg_robot.hpp), its
// main board's USB line on a pty or a TCP port, on a virtual clock paced to the wall clock or
// unpaced; the host (bus-send, ota-push, a user's script) commands it as it would the robot.
#include "rig/io/streams.hpp"
#include "rig/sim/serve.hpp"
#include "rig/sim/wheel_leg_run.hpp"

namespace rig::sim {

//! Serves until SIGINT or SIGTERM, the host's silence for idle_exit_s (wall clock) or max_time_s
//! (emulated); then writes the log (a row every main-board period) and the summary
//! ("rig.wheel-leg-serve-summary/1") and returns 0. `job` gives the model, the start heading,
//! the log, the summary, the precision and the overrides (--set); the robot starts at (0, 0).
//! Paced by P, emulated time t runs at wall time t0 + t / P, the host's bytes that arrive before
//! a physics step going to the main board at it. Unpaced, steps run back to back, each taking the
//! bytes that have arrived by its start, but when nothing can change the robot before the host's
//! next bytes (WheelLegRobot::waits_for_host: its twist stream wants a row, or it stands stopped
//! with the host silent) the emulation waits for them and emulated time stands still meanwhile:
//! a twist table streamed at full speed drives the robot as the same table does in-process.
int run_served_wheel_leg(const WheelLegRunOptions& job, const ServeOptions& serve, const io::Streams& streams);

} // namespace rig::sim
