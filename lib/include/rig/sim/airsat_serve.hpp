#pragma once
// sim-run airsat --serve: the emulated Airsat board. The job of sim-run airsat (the same board
// code against the same plant), with the board's serial line on a pty or a TCP port, on a
// virtual clock paced to the wall clock or unpaced.
#include <string>

#include "rig/io/streams.hpp"
#include "rig/sim/serve.hpp"
#include "rig/sim/sim_run_airsat.hpp"

namespace rig::sim {

using AirsatServeOptions = ServeOptions;

//! Serves until SIGINT or SIGTERM, the host's silence for idle_exit_s, or the run's time limit
//! (--max-time, emulated); then writes the
//! log and summary up to the last tick and returns 0.
//! Paced by P, tick k runs at wall time t0 + k * period / P, the host's bytes that arrive before it
//! going to the board at that tick. Unpaced, ticks run back to back, each taking the bytes that
//! have arrived by its start; but when only a line can change the board (IDLE or EMERGENCY, no line
//! queued), the emulator waits for the host's next bytes and emulated time stands still meanwhile.
int run_served_airsat(const AirsatRunOptions& job, const AirsatServeOptions& serve, const io::Streams& streams);

} // namespace rig::sim
