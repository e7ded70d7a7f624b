// The board state machine of thesis Figure 5.1: each transition, and EMERGENCY latched under
// every input but reset, over random event sequences.
#include <doctest/doctest.h>

#include <random>

#include "rigfw/board_state.hpp"
#include "support/seed.hpp"

using rigfw::BoardConfig;
using rigfw::BoardEvent;
using rigfw::BoardMachine;
using rigfw::BoardState;

TEST_CASE("each transition of Figure 5.1") {
  const BoardConfig cfg;
  BoardMachine m;
  CHECK(m.state == BoardState::idle);
  CHECK(board_step(cfg, m, BoardEvent::none, 100) == BoardState::idle);
  CHECK(board_step(cfg, m, BoardEvent::trajectory_done, 110) == BoardState::idle);
  CHECK(board_step(cfg, m, BoardEvent::start, 120) == BoardState::ready);
  // the countdown is 3 s from the start command, and a second start does not restart it
  CHECK(board_step(cfg, m, BoardEvent::start, 2000) == BoardState::ready);
  CHECK(board_step(cfg, m, BoardEvent::none, 3119) == BoardState::ready);
  CHECK(board_step(cfg, m, BoardEvent::none, 3120) == BoardState::running);
  CHECK(board_step(cfg, m, BoardEvent::start, 5000) == BoardState::running);
  CHECK(board_step(cfg, m, BoardEvent::trajectory_done, 9000) == BoardState::complete);
  CHECK(board_step(cfg, m, BoardEvent::none, 9010) == BoardState::idle);
  // EMERGENCY from each state, and only a reset leaves it
  for (BoardState from : {BoardState::idle, BoardState::ready, BoardState::running, BoardState::complete}) {
    BoardMachine e{from, 0};
    CHECK(board_step(cfg, e, BoardEvent::stop, 10) == BoardState::emergency);
    CHECK(board_step(cfg, e, BoardEvent::start, 20) == BoardState::emergency);
    CHECK(board_step(cfg, e, BoardEvent::trajectory_done, 30) == BoardState::emergency);
    CHECK(board_step(cfg, e, BoardEvent::none, 100000) == BoardState::emergency);
    CHECK(board_step(cfg, e, BoardEvent::reset, 100010) == BoardState::idle);
  }
}

TEST_CASE("the countdown survives the clock wrapping") {
  const BoardConfig cfg;
  BoardMachine m;
  board_step(cfg, m, BoardEvent::start, 0xFFFFF000u);
  CHECK(board_step(cfg, m, BoardEvent::none, 0xFFFFF000u + 2999u) == BoardState::ready);
  CHECK(board_step(cfg, m, BoardEvent::none, 0xFFFFF000u + 3000u) == BoardState::running); // wrapped
}

// the expected next state, from the thesis's description of Figure 5.1
static BoardState expected(BoardState s, BoardEvent e, bool countdown_over) {
  if (e == BoardEvent::reset) return BoardState::idle;
  if (s == BoardState::emergency) return BoardState::emergency;
  if (e == BoardEvent::stop) return BoardState::emergency;
  switch (s) {
    case BoardState::idle: return e == BoardEvent::start ? BoardState::ready : BoardState::idle;
    case BoardState::ready: return countdown_over ? BoardState::running : BoardState::ready;
    case BoardState::running: return e == BoardEvent::trajectory_done ? BoardState::complete : BoardState::running;
    case BoardState::complete: return BoardState::idle;
    default: return s;
  }
}

TEST_CASE("property: random event sequences follow Figure 5.1, EMERGENCY latched until reset") {
  const auto seed = rig::test::seed();
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  const BoardConfig cfg{500};
  const std::size_t sequences = rig::test::cases(100000);
  std::uniform_int_distribution<int> ev(0, 4), len(1, 40), gap(0, 400);
  std::bernoulli_distribution rare_reset(0.05);
  std::size_t emergencies = 0, completions = 0;
  for (std::size_t n = 0; n < sequences; ++n) {
    BoardMachine m;
    uint32_t now = static_cast<uint32_t>(rng());
    m.entered_ms = now;
    const int steps = len(rng);
    for (int k = 0; k < steps; ++k) {
      now += static_cast<uint32_t>(gap(rng));
      // resets are rare so that EMERGENCY is seen under long runs of other inputs
      auto e = static_cast<BoardEvent>(ev(rng));
      if (e == BoardEvent::reset && !rare_reset(rng)) e = BoardEvent::none;
      const BoardState before = m.state;
      const bool over = static_cast<uint32_t>(now - m.entered_ms) >= cfg.countdown_ms;
      const BoardState after = board_step(cfg, m, e, now);
      REQUIRE(after == expected(before, e, over));
      REQUIRE(m.state == after);
      if (after != before) REQUIRE(m.entered_ms == now);
      if (before == BoardState::emergency && e != BoardEvent::reset) REQUIRE(after == BoardState::emergency);
      emergencies += after == BoardState::emergency;
      completions += after == BoardState::complete;
    }
  }
  // the sequences reached the states the property is about
  CHECK(emergencies > sequences);
  CHECK(completions > 0);
}
