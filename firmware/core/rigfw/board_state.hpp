#pragma once
// A board's run state machine, after the Airsat firmware's (thesis 5.2, Figure 5.1): IDLE ->
// READY (countdown) -> RUNNING -> COMPLETE -> IDLE, and EMERGENCY from any state, latched until a
// reset. The joint board runs the same machine with no countdown and no end of trajectory.
#include <stdint.h>

namespace rigfw {

//! The five code states of thesis Figure 5.1; the numbers cross the wire in the log.
enum class BoardState : uint8_t { idle = 0, ready = 1, running = 2, complete = 3, emergency = 4 };

//! What can happen to the board between two ticks.
enum class BoardEvent : uint8_t {
  none = 0,            //!< nothing but the passing of time
  start = 1,           //!< the start button or the "start" line
  stop = 2,            //!< the emergency button or the "stop" line
  reset = 3,           //!< a manual reset of the board
  trajectory_done = 4, //!< the reference has run out
};

//! Read-only configuration of the machine.
struct BoardConfig {
  uint32_t countdown_ms = 3000; //!< READY lasts this long (thesis 5.2: a 3-second countdown)
};

//! The changing state: where the machine is and when it got there.
struct BoardMachine {
  BoardState state = BoardState::idle;
  uint32_t entered_ms = 0; //!< clock reading when `state` was entered
};

//! One tick: applies `event` at clock reading `now_ms` (wrap-safe) and returns the new state.
inline BoardState board_step(const BoardConfig& config, BoardMachine& m, BoardEvent event, uint32_t now_ms) {
  const auto enter = [&](BoardState s) {
    m.state = s;
    m.entered_ms = now_ms;
  };
  // a reset restarts the board from any state, EMERGENCY included
  if (event == BoardEvent::reset) {
    enter(BoardState::idle);
    return m.state;
  }
  // EMERGENCY is latched: only a reset leaves it
  if (m.state == BoardState::emergency) return m.state;
  // the stop command halts everything from any other state
  if (event == BoardEvent::stop) {
    enter(BoardState::emergency);
    return m.state;
  }
  switch (m.state) {
    case BoardState::idle:
      if (event == BoardEvent::start) enter(BoardState::ready);
      break;
    case BoardState::ready:
      // the countdown ends on its own; a repeated start does not restart it
      if (static_cast<uint32_t>(now_ms - m.entered_ms) >= config.countdown_ms) enter(BoardState::running);
      break;
    case BoardState::running:
      if (event == BoardEvent::trajectory_done) enter(BoardState::complete);
      break;
    case BoardState::complete:
      // actuators were reset on entry; the board returns to IDLE by itself on the next tick
      enter(BoardState::idle);
      break;
    case BoardState::emergency:
      break;
  }
  return m.state;
}

//! True in the states where the actuators may be driven.
constexpr bool actuators_enabled(BoardState s) { return s == BoardState::running; }

//! Lowercase name of a state, for serial messages.
constexpr const char* state_name(BoardState s) {
  switch (s) {
    case BoardState::idle: return "idle";
    case BoardState::ready: return "ready";
    case BoardState::running: return "running";
    case BoardState::complete: return "complete";
    case BoardState::emergency: return "emergency";
  }
  return "unknown";
}

} // namespace rigfw
