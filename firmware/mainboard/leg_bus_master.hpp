#pragma once
// The main board as the master of one leg's bus (paper section 2.3: one serial bus per leg from
// the Teensy 4.1 to the leg's three boards). The bus is half duplex: only the master starts an
// exchange, and it polls the boards in a fixed schedule. Every cycle (LegBusConfig::cycle_us) it
// polls the hip/wheel board, then joint 1, then joint 2: each slot sends the board its reference
// and waits for its state, the answer to that request (rigfw/link_requester.hpp on the asking end,
// the boards' rigfw/link_endpoint.hpp on theirs). A board not yet greeted gets a HELLO in its slot
// instead. A slot ends at the answer or at its deadline: the request's and the answer's bytes at
// the baud, plus the boards' turnaround allowance; a late or lost answer is counted and the
// request given up, never retried (the next cycle carries a newer reference). An emergency stop
// goes out as one broadcast to every board of the bus in the first moment the bus is free (at once
// when idle, else when the slot under way ends), before any further poll.
// Routing: a frame the host sent to a board of this bus (or to all of them) is relayed as it came,
// in a slot of its own: in the idle time after the cycle's polls when its slot fits before the
// next cycle, else after the next cycle's polls (the first after a cycle's polls always goes, so
// a long one, a flash write's, makes that cycle late rather than wait for ever). A slot lasts the
// frame, the longest answer its request can have and the turnaround, plus the flash's stall for
// a request that writes flash; a broadcast's, only the frame. The board answers the host (its
// second peer, rigfw/link_endpoint.hpp), and the master hands that answer back for the host's
// line. One routed request and one broadcast wait at a time; another is refused (a request's
// retry comes; the host resends a broadcast it was told was refused), and counted. A stop waits
// for the slot under way: with a relayed exchange in flight, for up to that slot's length, which
// while a board runs is at most LegBusConfig::running_slot_max_us (a longer frame is refused then).
// Units: the clock in microseconds (wrap-safe differences).
#include <stddef.h>
#include <stdint.h>

#include "rigfw/bus_address.hpp"
#include "rigfw/frame.hpp"
#include "rigfw/frame_decoder.hpp"
#include "rigfw/leg_message_codec.hpp"
#include "rigfw/leg_messages.hpp"
#include "rigfw/link_messages.hpp"
#include "rigfw/link_requester.hpp"
#include "righal/serial.hpp"

namespace mainboard {

//! A leg bus's timing.
struct LegBusConfig {
  uint32_t baud = 1000000;    //!< 8N1: 10 bits a byte (doc/design.md, The leg buses: why 1 Mbit/s)
  uint32_t cycle_us = 10000;  //!< every board polled once a cycle (share/rig/wheel-leg.json bus_latency_s)
  uint32_t turnaround_us = 100; //!< the time a board may take to start its answer after a request ends
  //! The longest a board's CPU stalls writing its flash in one request (the SAMD21: a 6 ms row
  //! erase and 2.5 ms a page; a chunk opens a row and fills up to four pages): a relayed request
  //! that writes flash waits this much longer for its answer.
  uint32_t flash_stall_us = 20000;
  //! While a board of the bus is READY or RUNNING, a relayed exchange may hold the bus this long
  //! at most (its frame, its longest answer, the turnaround): a longer one is refused, so that an
  //! emergency stop waits no more than this and its own frame (3.2 ms, inside a joint's 5 ms
  //! control period). A 240-byte ping, 5.2 ms, waits for the boards to stop.
  uint32_t running_slot_max_us = 3000;
};

//! The wire bytes of a frame with a payload of `len` bytes (COBS's worst case and the delimiter).
constexpr size_t frame_wire_bytes(size_t len) { return rigfw::cobs_max_encoded(rigfw::frame_header_bytes + len + rigfw::frame_crc_bytes) + 1; }

//! What a leg bus's master has counted since it started.
struct LegBusCounts {
  uint32_t cycles = 0;      //!< cycles begun
  uint32_t overruns = 0;    //!< cycles begun late: the last one's work still running at their time
  uint32_t polls = 0;       //!< references sent
  uint32_t states = 0;      //!< states received in answer
  uint32_t greetings = 0;   //!< HELLOs sent
  uint32_t timeouts = 0;    //!< slots that ended at their deadline
  uint32_t refusals = 0;    //!< NACKs (the board's fault code is in its state)
  uint32_t restarts = 0;    //!< boards seen restarting (greeted again)
  uint32_t estops = 0;      //!< emergency stop broadcasts sent
  uint32_t bad_frames = 0;  //!< frames the decoder refused
  uint32_t routed = 0;      //!< host frames relayed
  uint32_t routed_answers = 0; //!< answers relayed back to the host
  uint32_t route_refused = 0;  //!< host frames refused while another waited
  uint32_t routed_timeouts = 0; //!< relayed requests whose answer did not come by the deadline
  uint32_t route_too_long = 0;  //!< host frames refused as too long while a board ran
};

template <class S>
class LegBusMaster {
 public:
  static constexpr uint8_t boards = rigfw::leg_board_count;

  //! The master of leg `leg`'s bus, starting with `session` (fresh at each start, never 0).
  LegBusMaster(uint8_t leg, const LegBusConfig& config, uint16_t session)
      : leg_(leg), config_(config),
        req_{{rigfw::main_board_address, rigfw::leg_board_address(leg, 0), session},
             {rigfw::main_board_address, rigfw::leg_board_address(leg, 1), session},
             {rigfw::main_board_address, rigfw::leg_board_address(leg, 2), session}} {
    refs_.hip.to = {leg, rigfw::hip_board};
    for (uint8_t j = 0; j < 2; ++j) refs_.joint[j].to = {leg, static_cast<uint8_t>(j + 1)};
  }

  //! What the next polls carry (the main board's tick, mainboard_app.hpp).
  void set_references(const rigfw::LegReference<S>& r) {
    refs_ = r;
    refs_.hip.to = {leg_, rigfw::hip_board};
    for (uint8_t j = 0; j < 2; ++j) refs_.joint[j].to = {leg_, static_cast<uint8_t>(j + 1)};
  }

  //! Every board of this bus stops, as soon as the bus is free.
  void emergency_stop() { stop_wanted_ = true; }

  //! A frame from the host for a board of this bus (or a broadcast to them), relayed in a slot of
  //! its own. False, and nothing kept, while another of its kind (a request, a broadcast) waits.
  bool route(const rigfw::FrameHeader& h, const uint8_t* payload) {
    // while a board runs, no exchange may hold the bus longer than a stop may wait (a running
    // board refuses to write flash, so its answer comes without the flash's stall)
    if (boards_active() && routed_slot_us(h, false) > config_.running_slot_max_us) {
      ++counts_.route_too_long;
      return false;
    }
    // a broadcast waits apart (nobody answers it, so no retry would bring it again)
    const bool broadcast = is_broadcast(h.dst);
    bool& waiting = broadcast ? routed_broadcast_waiting_ : routed_waiting_;
    if (waiting) {
      ++counts_.route_refused;
      return false;
    }
    (broadcast ? broadcast_ : routed_) = h;
    uint8_t* keep = broadcast ? broadcast_payload_ : routed_payload_;
    for (uint8_t k = 0; k < h.len; ++k) keep[k] = payload[k];
    waiting = true;
    return true;
  }

  //! The wire bytes of the answer a relayed frame got, for the host's line (room for
  //! max_wire_bytes); 0 when none waits.
  size_t take_routed_answer(uint8_t* out) {
    if (!answer_waiting_) return 0;
    answer_waiting_ = false;
    return rigfw::encode_frame(answer_, answer_payload_, out);
  }

  //! Call from the main loop, often: takes what the line received and runs the schedule at clock
  //! reading `now_us`.
  void poll(uint32_t now_us, righal::Serial& line) {
    receive(line, now_us);
    if (slot_busy_ && (answered_ || static_cast<int32_t>(now_us - deadline_us_) >= 0)) end_slot();
    if (slot_busy_) return;
    if (stop_wanted_) {
      send_stop(now_us, line);
      return;
    }
    if (!in_cycle_) {
      // a relayed frame in the idle time, when its slot ends before the next cycle
      if (started_ && routed_fits(now_us)) {
        start_routed_slot(now_us, line);
        return;
      }
      if (started_ && static_cast<int32_t>(now_us - cycle_start_us_) < 0) return;
      // the cycle's time has come: late (the last one's work still running then) counts as an
      // overrun; a whole cycle late, the schedule starts again from now
      if (started_ && now_us - cycle_start_us_ > config_.turnaround_us) ++counts_.overruns;
      if (started_ && now_us - cycle_start_us_ >= config_.cycle_us) cycle_start_us_ = now_us;
      if (!started_) cycle_start_us_ = now_us;
      started_ = in_cycle_ = true;
      next_board_ = 0;
      routed_this_cycle_ = false;
      ++counts_.cycles;
    }
    // after the polls: a broadcast, or a relayed frame when it fits before the next cycle (the
    // first of a cycle always goes, so a long one is not starved; it makes the next cycle late)
    if (next_board_ == boards && (routed_fits(now_us) || ((routed_broadcast_waiting_ || routed_waiting_) && !routed_this_cycle_))) {
      start_routed_slot(now_us, line);
      return;
    }
    if (next_board_ == boards) {
      in_cycle_ = false;
      cycle_start_us_ += config_.cycle_us;
      return;
    }
    start_slot(next_board_++, now_us, line);
  }

  //! The boards' last states (the hip's, joint 1's, joint 2's), and when each came.
  [[nodiscard]] const rigfw::LegState<S>& states() const { return states_; }
  [[nodiscard]] uint32_t state_time_us(uint8_t board) const { return state_us_[board]; }
  [[nodiscard]] bool has_state(uint8_t board) const { return have_state_[board]; }
  [[nodiscard]] const LegBusCounts& counts() const { return counts_; }
  [[nodiscard]] const LegBusConfig& config() const { return config_; }
  [[nodiscard]] bool greeted(uint8_t board) const { return req_[board].greeted(); }

  //! True when a board's last state was READY or RUNNING.
  [[nodiscard]] bool boards_active() const {
    const auto active = [](rigfw::BoardState s) { return s == rigfw::BoardState::ready || s == rigfw::BoardState::running; };
    return active(states_.hip.state) || active(states_.joint[0].state) || active(states_.joint[1].state);
  }

 private:
  void start_slot(uint8_t board, uint32_t now_us, righal::Serial& line) {
    uint8_t wire[rigfw::max_wire_bytes];
    rigfw::LinkRequester& r = req_[board];
    size_t n = 0;
    size_t answer_len = 0;
    if (!r.greeted()) {
      n = r.hello(wire);
      answer_len = rigfw::hello_bytes;
      ++counts_.greetings;
    } else {
      uint8_t p[rigfw::reference_message_bytes];
      const rigfw::MessageId id = board == rigfw::hip_board ? rigfw::MessageId::hip_reference : rigfw::MessageId::joint_reference;
      const size_t len = board == rigfw::hip_board ? rigfw::encode(refs_.hip, p) : rigfw::encode(refs_.joint[board - 1], p);
      n = r.request(id, p, static_cast<uint8_t>(len), true, wire);
      answer_len = board == rigfw::hip_board ? rigfw::hip_state_message_bytes : rigfw::joint_state_message_bytes;
      ++counts_.polls;
    }
    (void)line.write(reinterpret_cast<const char*>(wire), n);
    slot_board_ = board;
    slot_busy_ = true;
    answered_ = false;
    deadline_us_ = now_us + wire_time_us(n + frame_wire_bytes(answer_len)) + config_.turnaround_us;
  }

  static constexpr bool is_broadcast(uint8_t dst) { return rigfw::bus_of(dst) == rigfw::every || rigfw::node_of(dst) == rigfw::every; }

  // the frame a routed slot sends next: a waiting broadcast first
  [[nodiscard]] const rigfw::FrameHeader& next_routed() const { return routed_broadcast_waiting_ ? broadcast_ : routed_; }

  // a relayed frame's slot at most: the frame; unless a broadcast, the largest answer its request
  // can have (a ping's echo, else param_info's 37 bytes) and the turnaround; for a request that
  // writes the board's flash, the flash's stall
  [[nodiscard]] uint32_t routed_slot_us(const rigfw::FrameHeader& h, bool with_flash_stall = true) const {
    const uint32_t frame = wire_time_us(frame_wire_bytes(h.len));
    if (is_broadcast(h.dst)) return frame;
    const auto id = static_cast<rigfw::MessageId>(h.msg_id);
    const size_t answer = id == rigfw::MessageId::ping ? h.len : routed_answer_max;
    const bool writes_flash = id == rigfw::MessageId::param_save || id == rigfw::MessageId::identity_set ||
                              id == rigfw::MessageId::ota_start || id == rigfw::MessageId::ota_chunk ||
                              id == rigfw::MessageId::ota_finish || id == rigfw::MessageId::ota_confirm ||
                              id == rigfw::MessageId::ota_rollback;
    return frame + wire_time_us(frame_wire_bytes(answer)) + config_.turnaround_us +
           (writes_flash && with_flash_stall ? config_.flash_stall_us : 0);
  }

  // a relayed frame is waiting and its slot ends before the next cycle begins
  [[nodiscard]] bool routed_fits(uint32_t now_us) const {
    if (!routed_waiting_ && !routed_broadcast_waiting_) return false;
    const uint32_t next_cycle = in_cycle_ ? cycle_start_us_ + config_.cycle_us : cycle_start_us_;
    return static_cast<int32_t>(next_cycle - (now_us + routed_slot_us(next_routed()))) >= 0;
  }

  void start_routed_slot(uint32_t now_us, righal::Serial& line) {
    const bool broadcast = routed_broadcast_waiting_;
    const rigfw::FrameHeader& h = broadcast ? broadcast_ : routed_;
    uint8_t wire[rigfw::max_wire_bytes] = {};
    const size_t n = rigfw::encode_frame(h, broadcast ? broadcast_payload_ : routed_payload_, wire);
    (void)line.write(reinterpret_cast<const char*>(wire), n);
    (broadcast ? routed_broadcast_waiting_ : routed_waiting_) = false;
    routed_this_cycle_ = true;
    ++counts_.routed;
    // a broadcast has no answer: the slot ends with its bytes
    slot_board_ = broadcast ? boards : routed_slot;
    routed_from_ = h.dst;
    slot_busy_ = true;
    answered_ = false;
    deadline_us_ = now_us + routed_slot_us(h);
  }

  void send_stop(uint32_t now_us, righal::Serial& line) {
    const rigfw::FrameHeader h{rigfw::wire_version, 0, req_[0].session(), stop_seq_++, rigfw::bus_address(rigfw::bus_of(rigfw::leg_board_address(leg_, 0)), rigfw::every),
                               rigfw::main_board_address, static_cast<uint8_t>(rigfw::MessageId::emergency_stop), 0};
    uint8_t wire[rigfw::max_wire_bytes];
    const size_t n = rigfw::encode_frame(h, nullptr, wire);
    (void)line.write(reinterpret_cast<const char*>(wire), n);
    stop_wanted_ = false;
    ++counts_.estops;
    // nobody answers a broadcast: the bus is ours again once it is sent
    slot_board_ = boards;
    slot_busy_ = true;
    answered_ = false;
    deadline_us_ = now_us + wire_time_us(n);
  }

  void end_slot() {
    if (!answered_ && slot_board_ < boards) {
      ++counts_.timeouts;
      req_[slot_board_].give_up();
    }
    if (!answered_ && slot_board_ == routed_slot) ++counts_.routed_timeouts;
    slot_busy_ = false;
  }

  void receive(righal::Serial& line, uint32_t now_us) {
    for (int c = line.read(); c >= 0; c = line.read()) {
      const rigfw::FrameStatus s = decoder_.push(static_cast<uint8_t>(c));
      if (s == rigfw::FrameDecoder::pending) continue;
      if (s != rigfw::FrameStatus::ok) {
        ++counts_.bad_frames;
        continue;
      }
      take(decoder_.header(), decoder_.payload(), now_us);
    }
  }

  // an answer: the board whose address sent it
  void take(const rigfw::FrameHeader& h, const uint8_t* payload, uint32_t now_us) {
    if (rigfw::bus_of(h.src) != rigfw::bus_of(rigfw::leg_board_address(leg_, 0))) return;
    // a board's answer to the host: relayed back (the last one, should a board answer twice)
    if (h.dst == rigfw::host_address) {
      answer_ = h;
      for (uint8_t k = 0; k < h.len; ++k) answer_payload_[k] = payload[k];
      answer_waiting_ = true;
      ++counts_.routed_answers;
      if (slot_busy_ && slot_board_ == routed_slot && h.src == routed_from_) answered_ = true;
      return;
    }
    const uint8_t board = rigfw::node_of(h.src);
    if (board >= boards) return;
    const rigfw::LinkResponse r = req_[board].receive(h, payload);
    const bool for_slot = slot_busy_ && board == slot_board_;
    switch (r.result) {
      case rigfw::LinkResult::greeted:
        if (for_slot) answered_ = true;
        break;
      case rigfw::LinkResult::done:
        if (for_slot) answered_ = true;
        store_state(board, r, now_us);
        break;
      case rigfw::LinkResult::refused:
        if (for_slot) answered_ = true;
        ++counts_.refusals;
        break;
      case rigfw::LinkResult::not_executed:
      case rigfw::LinkResult::uncertain:
      case rigfw::LinkResult::restarted:
        // the board started again: it is greeted in its next slot
        ++counts_.restarts;
        if (for_slot) answered_ = true;
        break;
      case rigfw::LinkResult::none: break;
    }
  }

  void store_state(uint8_t board, const rigfw::LinkResponse& r, uint32_t now_us) {
    bool ok = false;
    if (board == rigfw::hip_board && r.id == rigfw::MessageId::hip_state) ok = rigfw::decode(r.payload, r.len, states_.hip);
    if (board != rigfw::hip_board && r.id == rigfw::MessageId::joint_state) ok = rigfw::decode(r.payload, r.len, states_.joint[board - 1]);
    if (!ok) return;
    ++counts_.states;
    have_state_[board] = true;
    state_us_[board] = now_us;
  }

  [[nodiscard]] uint32_t wire_time_us(size_t bytes) const {
    return static_cast<uint32_t>((static_cast<uint64_t>(bytes) * 10u * 1000000u + config_.baud - 1) / config_.baud);
  }

  static constexpr uint8_t routed_slot = boards + 1; // slot_board_ of a relayed frame's slot
  static constexpr size_t routed_answer_max = 37;     // param_info, the longest answer but a ping's

  uint8_t leg_;
  LegBusConfig config_;
  rigfw::FrameHeader routed_{};
  uint8_t routed_payload_[rigfw::max_payload_bytes] = {};
  bool routed_waiting_ = false;
  uint8_t routed_from_ = 0;
  bool routed_this_cycle_ = false;
  rigfw::FrameHeader broadcast_{};
  uint8_t broadcast_payload_[rigfw::max_payload_bytes] = {};
  bool routed_broadcast_waiting_ = false;
  rigfw::FrameHeader answer_{};
  uint8_t answer_payload_[rigfw::max_payload_bytes] = {};
  bool answer_waiting_ = false;
  rigfw::LinkRequester req_[boards];
  rigfw::FrameDecoder decoder_;
  rigfw::LegReference<S> refs_;
  rigfw::LegState<S> states_;
  uint32_t state_us_[boards] = {};
  bool have_state_[boards] = {};
  bool started_ = false;
  bool in_cycle_ = false;
  bool slot_busy_ = false;
  bool answered_ = false;
  bool stop_wanted_ = false;
  uint8_t next_board_ = 0;
  uint8_t slot_board_ = 0;
  uint16_t stop_seq_ = 0;
  uint32_t cycle_start_us_ = 0;
  uint32_t deadline_us_ = 0;
  LegBusCounts counts_;
};

} // namespace mainboard
