// The update pushed in chunks over the bus (rigfw/ota_service.hpp through the boards' handlers),
// from the host through the main board's routing and a leg bus at 1 Mbit/s, in emulated time: a
// joint refuses it while running; stopped, it stages the image, and its next boot runs it on
// trial. The link cut at every chunk and at the finish, the request or its answer lost: the host
// asks the board where it is and goes on from there, so the bytes sent stay within the image and
// one chunk a cut. Then twelve boards, the three of each leg one after the other and the legs at
// once, in at most 1.3 times the time of one leg's three: their transfers, and their whole
// updates (rig/ota/board_update.hpp: check, push, reboot, the bootloader's swap, the self-test).
// Over WiFi (rigfw/ota_fetch.hpp from rig/ota/image_server.hpp over loopback TCP), all twelve at
// once in at most 1.3 times one board's. CI.
#include <doctest/doctest.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "firmware/board_requests.hpp"
#include "firmware/robot_boards.hpp"
#include "rig/ota/board_update.hpp"
#include "rig/ota/bus_push.hpp"
#include "rig/ota/image_server.hpp"
#include "rig/ota/image_file.hpp"
#include "rigfw/boot_loader.hpp"
#include "rigfw/ota_service.hpp"

using leg_bus_test::Host;
using leg_bus_test::Robot;
using rigfw::LinkResult;
using rigfw::MessageId;

namespace {

constexpr std::uint32_t chunk_bytes = 232; // ota_chunk's 236 less a 4-byte margin

// the host's push (rig/ota/bus_push.hpp) to one board, a request at a time; `cut`: the chunk (by
// count sent) whose request, or answer, the link loses. Returns the image bytes sent in chunks.
// `cut` -1: the finish's answer.
std::uint64_t push(Host& h, std::size_t end, const std::vector<std::uint8_t>& image, std::optional<int> cut, bool lose_answer) {
  rig::ota::BusPush p(image, chunk_bytes, false);
  int chunks = 0;
  bool finish_cut = cut && *cut == -1;
  while (!p.done() && !p.failed()) {
    const rig::ota::BusPush::Request q = p.next();
    if (q.id == MessageId::ota_chunk && cut && *cut == chunks++) (lose_answer ? h.lose_next_answer : h.lose_next_request) = true;
    if (q.id == MessageId::ota_finish && finish_cut) {
      finish_cut = false;
      (lose_answer ? h.lose_next_answer : h.lose_next_request) = true;
    }
    const auto got = h.ask(end, q.id, q.payload);
    rig::ota::BusProgress progress;
    if (got.first == LinkResult::done && rig::ota::read_progress(h.payload, progress)) {
      p.answered(progress);
    } else if (got.first == LinkResult::refused) {
      p.refused(h.last_fault);
    } else {
      h.ends[end].give_up();
      p.lost();
    }
  }
  CHECK_MESSAGE(p.done(), p.error());
  return p.bytes_sent();
}

std::vector<std::uint8_t> new_image() {
  std::vector<std::uint8_t> payload(3000);
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i * 131 + 7);
  return rig::ota::pack_image(payload, rigfw::OtaBoard::joint, {1, 1, 0}, std::nullopt);
}

// a robot whose boards the host has stopped, and the host greeted by leg 1's joint 1
struct Stopped {
  Robot r;
  Host h{r};
  std::size_t main = h.add(rigfw::main_board_address);
  std::size_t joint = h.add(rigfw::leg_board_address(1, 1));
  Stopped() {
    REQUIRE(h.greet(main) == LinkResult::greeted);
    r.run_for(50'000);
    h.broadcast_stop(main);
    r.run_for(20'000);
    REQUIRE(r.leg[1]->joint1.app->state() == rigfw::BoardState::emergency);
    REQUIRE(h.greet(joint) == LinkResult::greeted);
  }
};

void check_boots_new(Robot& r) {
  righost::SodiumVerifier verifier;
  const rigfw::BootResult b = rigfw::boot(r.leg[1]->joint1.flash, rigfw::joint_ota_layout, rigfw::OtaBoard::joint, verifier);
  CHECK(b.outcome == rigfw::BootOutcome::run_trial);
  CHECK(b.header.version == rigfw::OtaVersion{1, 1, 0});
}

} // namespace

TEST_CASE("ota over the bus: refused while the joint runs; stopped, staged through the main board, and run on trial at the next boot") {
  {
    Robot r;
    Host h(r);
    const std::size_t main = h.add(rigfw::main_board_address);
    const std::size_t joint = h.add(rigfw::leg_board_address(1, 1));
    REQUIRE(h.greet(main) == LinkResult::greeted);
    r.run_for(50'000);
    REQUIRE(r.leg[1]->joint1.app->state() == rigfw::BoardState::running);
    REQUIRE(h.greet(joint) == LinkResult::greeted);
    const auto refused = h.ask(joint, MessageId::ota_start, {0xA0, 0x0F, 0, 0}); // 4000 bytes
    CHECK(refused.first == LinkResult::refused);
    CHECK(h.last_fault == rigfw::Fault::refused_in_state);
    CHECK(h.ask(joint, MessageId::ota_query).first == LinkResult::done); // a query is always answered
  }
  Stopped s;
  const std::vector<std::uint8_t> image = new_image();
  const std::uint32_t at = s.r.now_us;
  CHECK(push(s.h, s.joint, image, std::nullopt, false) == image.size());
  const std::uint32_t took_us = s.r.now_us - at;
  check_boots_new(s.r);
  // a chunk at most every two cycles: the routed slot fits once in each cycle's idle time, and
  // the chunk's page writes (2.5 ms each, a row erase 6 ms) hold its answer past the next slot
  CHECK(took_us < (2 * (image.size() / chunk_bytes) + 5) * s.r.config.bus.cycle_us);
  MESSAGE("ota over the bus: " << image.size() << " bytes in " << took_us / 1000.0 << " ms of emulated time ("
                               << image.size() / (took_us * 1e-6) / 1000 << " kB/s through a 1 Mbit/s leg bus)");
}

TEST_CASE("ota over the bus: a cut at every chunk, request or answer lost, resumes from the board's offset") {
  const std::vector<std::uint8_t> image = new_image();
  const int chunks = static_cast<int>((image.size() + chunk_bytes - 1) / chunk_bytes);
  int tried = 0;
  for (const bool lose_answer : {false, true})
    for (int cut = -1; cut < chunks; ++cut) { // -1: the finish
      CAPTURE(cut);
      CAPTURE(lose_answer);
      Stopped s;
      const std::uint64_t sent = push(s.h, s.joint, image, cut, lose_answer);
      CHECK(sent <= image.size() + chunk_bytes);
      check_boots_new(s.r);
      ++tried;
    }
  CHECK(tried == 2 * (chunks + 1));
  MESSAGE("ota over the bus: " << tried << " cut points, the image's " << chunks << " chunks and its finish each losing the request and then the answer");
}

namespace {

// the pushes of `targets` (host end, image), the boards of a leg one after the other, the legs at
// once: each leg's current push has one request out at a time; a request unanswered in 30 ms is
// lost. Returns the emulated time from the first request to the last answer.
std::uint32_t push_all(Robot& r, Host& h, const std::vector<std::vector<std::pair<std::size_t, std::vector<std::uint8_t>>>>& legs) {
  struct Leg {
    std::size_t at = 0;
    std::optional<rig::ota::BusPush> push;
    bool waiting = false;
    std::uint32_t sent_us = 0;
  };
  std::vector<Leg> state(legs.size());
  const std::uint32_t start = r.now_us;
  for (;;) {
    bool busy = false;
    for (std::size_t l = 0; l < legs.size(); ++l) {
      Leg& s = state[l];
      if (s.push && (s.push->done() || s.push->failed())) {
        REQUIRE_MESSAGE(s.push->done(), s.push->error());
        s.push.reset();
        ++s.at;
      }
      if (s.at == legs[l].size()) continue;
      busy = true;
      if (!s.push) s.push.emplace(legs[l][s.at].second, chunk_bytes, false);
      if (s.waiting) continue;
      const rig::ota::BusPush::Request q = s.push->next();
      std::uint8_t wire[rigfw::max_wire_bytes];
      h.write(wire, h.ends[legs[l][s.at].first].request(q.id, q.payload.data(), static_cast<std::uint8_t>(q.payload.size()), true, wire));
      s.waiting = true;
      s.sent_us = r.now_us;
    }
    if (!busy) return r.now_us - start;
    r.step();
    // the answers, each to the push whose end it answers
    for (char c : r.host_line.sent) {
      if (h.d.push(static_cast<std::uint8_t>(c)) != rigfw::FrameStatus::ok) continue;
      for (std::size_t l = 0; l < legs.size(); ++l) {
        Leg& s = state[l];
        if (!s.waiting) continue;
        const rigfw::LinkResponse resp = h.ends[legs[l][s.at].first].receive(h.d.header(), h.d.payload());
        rig::ota::BusProgress progress;
        if (resp.result == LinkResult::done && rig::ota::read_progress({resp.payload, resp.len}, progress)) {
          s.push->answered(progress);
          s.waiting = false;
        } else if (resp.result == LinkResult::refused) {
          s.push->refused(resp.fault);
          s.waiting = false;
        }
      }
    }
    r.host_line.sent.clear();
    for (std::size_t l = 0; l < legs.size(); ++l) {
      Leg& s = state[l];
      if (s.waiting && r.now_us - s.sent_us > 30'000) {
        h.ends[legs[l][s.at].first].give_up();
        s.push->lost();
        s.waiting = false;
      }
    }
  }
}

std::vector<std::uint8_t> image_for(rigfw::OtaBoard board) {
  std::vector<std::uint8_t> payload(3000);
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i * 31 + static_cast<int>(board));
  return rig::ota::pack_image(payload, board, {1, 1, 0}, std::nullopt);
}

// a stopped robot whose host has greeted the three boards of `legs` legs; the pushes, per leg
struct Fleet {
  Stopped s;
  std::vector<std::vector<std::pair<std::size_t, std::vector<std::uint8_t>>>> legs;
  explicit Fleet(int leg_count) {
    for (std::uint8_t l = 0; l < leg_count; ++l) {
      legs.emplace_back();
      for (std::uint8_t j = 0; j < 3; ++j) {
        const std::size_t end = j == 1 && l == 1 ? s.joint : s.h.add(rigfw::leg_board_address(l, j));
        if (!(j == 1 && l == 1)) REQUIRE(s.h.greet(end) == LinkResult::greeted);
        legs.back().emplace_back(end, image_for(j == 0 ? rigfw::OtaBoard::hip : rigfw::OtaBoard::joint));
      }
    }
  }
};

void check_all_staged(Robot& r, int leg_count) {
  righost::SodiumVerifier verifier;
  for (int l = 0; l < leg_count; ++l) {
    CAPTURE(l);
    CHECK(rigfw::boot(r.leg[l]->hip.flash, rigfw::joint_ota_layout, rigfw::OtaBoard::hip, verifier).outcome == rigfw::BootOutcome::run_trial);
    CHECK(rigfw::boot(r.leg[l]->joint1.flash, rigfw::joint_ota_layout, rigfw::OtaBoard::joint, verifier).outcome == rigfw::BootOutcome::run_trial);
    CHECK(rigfw::boot(r.leg[l]->joint2.flash, rigfw::joint_ota_layout, rigfw::OtaBoard::joint, verifier).outcome == rigfw::BootOutcome::run_trial);
  }
}

} // namespace

TEST_CASE("ota over the bus: twelve boards, the legs at once, in at most 1.3 times one leg's three") {
  // one leg's three boards, then every leg's
  Fleet one(1);
  const std::uint32_t t3 = push_all(one.s.r, one.s.h, one.legs);
  Fleet all(4);
  const std::uint32_t t12 = push_all(all.s.r, all.s.h, all.legs);
  check_all_staged(all.s.r, 4);
  CHECK(t12 <= 1.3 * t3);
  MESSAGE("ota over the bus: one leg's 3 boards in " << t3 / 1000.0 << " ms, all 12 in " << t12 / 1000.0 << " ms (" << double(t12) / t3
                                                      << " times) of emulated time");
}

namespace {

using UpdateClock = rig::ota::BoardUpdate::Clock;
UpdateClock::time_point at_us(std::uint32_t us) { return UpdateClock::time_point(std::chrono::microseconds(us)); }

// a board's whole update (rig/ota/board_update.hpp) driven in emulated time, a request at a time;
// a board found restarted is greeted anew. Returns the emulated time it took.
std::uint32_t update_board(Host& h, std::size_t end, rig::ota::BoardUpdate& u) {
  const std::uint32_t start = h.r.now_us;
  while (!u.ended()) {
    REQUIRE_MESSAGE(h.r.now_us - start < 120'000'000u, rig::ota::BoardUpdate::stage_name(u.stage()) << " at offset " << u.offset());
    const auto q = u.next(at_us(h.r.now_us));
    if (!q) {
      h.r.run_for(10'000);
      continue;
    }
    if (!h.ends[end].greeted() && h.greet(end) != LinkResult::greeted) {
      u.lost(at_us(h.r.now_us));
      continue;
    }
    auto got = h.ask(end, q->id, q->payload);
    if (got.first == LinkResult::not_executed && h.greet(end) == LinkResult::greeted) got = h.ask(end, q->id, q->payload);
    if (got.first == LinkResult::done) {
      u.answered({h.last_id, h.last_id == MessageId::ack ? std::vector<std::uint8_t>{} : h.payload}, at_us(h.r.now_us));
    } else if (got.first == LinkResult::refused) {
      u.refused(h.last_fault, 0);
    } else {
      h.ends[end].give_up();
      u.lost(at_us(h.r.now_us));
    }
  }
  return h.r.now_us - start;
}

} // namespace

TEST_CASE("ota over the bus: a board's whole update, reboot, swap and self-test, then its sibling's on the same bus") {
  Stopped s;
  const std::vector<std::uint8_t> image = new_image();
  rigfw::OtaHeader header;
  REQUIRE(rigfw::decode_ota_header(image.data(), header) == rigfw::OtaHeaderStatus::ok);
  rig::ota::BoardUpdate first(image, header, {});
  const std::uint32_t took = update_board(s.h, s.joint, first);
  CHECK_MESSAGE(first.result() == rig::ota::BoardUpdate::Result::updated, first.message());
  CHECK(s.r.leg[1]->joint1.firmware == rigfw::OtaVersion{1, 1, 0});
  const std::size_t sibling = s.h.add(rigfw::leg_board_address(1, 2));
  REQUIRE(s.h.greet(sibling) == LinkResult::greeted);
  rig::ota::BoardUpdate second(image, header, {});
  update_board(s.h, sibling, second);
  CHECK_MESSAGE(second.result() == rig::ota::BoardUpdate::Result::updated, second.message());
  CHECK(s.r.leg[1]->joint2.firmware == rigfw::OtaVersion{1, 1, 0});
  CHECK(first.bytes_sent() == image.size());
  MESSAGE("a whole update: " << took / 1000.0 << " ms of emulated time, " << first.bytes_sent() << " bytes sent");
}

namespace {

// the whole updates (check, push, reboot, swap, self-test) of `legs`' boards (host end, image),
// the boards of a leg one after the other, the legs at once, each leg's current board with one
// request out at a time, a board found restarted greeted anew; unanswered in 30 ms: lost. Returns
// the emulated time from the first request to the last board's end.
std::uint32_t update_all(Robot& r, Host& h, const std::vector<std::vector<std::pair<std::size_t, std::vector<std::uint8_t>>>>& legs,
                         const std::vector<rig::ota::UpdateOptions>& lane_options = {}) {
  struct Leg {
    std::size_t at = 0;
    std::optional<rig::ota::BoardUpdate> update;
    std::optional<rig::ota::BusPush::Request> out; // the request waiting (or, while greeting, to send)
    bool greeting = false;
    std::uint32_t sent_us = 0;
  };
  std::vector<Leg> state(legs.size());
  const std::uint32_t start = r.now_us;
  std::uint8_t wire[rigfw::max_wire_bytes];
  const auto send = [&](Leg& s, rigfw::LinkRequester& end) {
    s.greeting = !end.greeted();
    h.write(wire, s.greeting ? end.hello(wire) : end.request(s.out->id, s.out->payload.data(), static_cast<std::uint8_t>(s.out->payload.size()), true, wire));
    s.sent_us = r.now_us;
  };
  for (;;) {
    REQUIRE(r.now_us - start < 300'000'000u);
    bool busy = false;
    for (std::size_t l = 0; l < legs.size(); ++l) {
      Leg& s = state[l];
      if (s.update && s.update->ended()) {
        REQUIRE_MESSAGE(s.update->result() == rig::ota::BoardUpdate::Result::updated, s.update->message());
        s.update.reset();
        ++s.at;
      }
      if (s.at == legs[l].size()) continue;
      busy = true;
      rigfw::OtaHeader header;
      if (!s.update) {
        REQUIRE(rigfw::decode_ota_header(legs[l][s.at].second.data(), header) == rigfw::OtaHeaderStatus::ok);
        s.update.emplace(legs[l][s.at].second, header, lane_options.empty() ? rig::ota::UpdateOptions{} : lane_options[l]);
      }
      if (s.out) continue;
      s.out = s.update->next(at_us(r.now_us));
      if (s.out) send(s, h.ends[legs[l][s.at].first]);
    }
    if (!busy) return r.now_us - start;
    r.step();
    // the answers, each to the update whose end it answers
    for (char c : r.host_line.sent) {
      if (h.d.push(static_cast<std::uint8_t>(c)) != rigfw::FrameStatus::ok) continue;
      for (std::size_t l = 0; l < legs.size(); ++l) {
        Leg& s = state[l];
        if (!s.out) continue;
        auto& end = h.ends[legs[l][s.at].first];
        const rigfw::LinkResponse resp = end.receive(h.d.header(), h.d.payload());
        if (resp.result == LinkResult::greeted && s.greeting) {
          send(s, end);
        } else if (resp.result == LinkResult::done && !s.greeting) {
          s.update->answered({resp.id, std::vector<std::uint8_t>(resp.payload, resp.payload + resp.len)}, at_us(r.now_us));
          s.out.reset();
        } else if (resp.result == LinkResult::refused) {
          s.update->refused(resp.fault, resp.detail);
          s.out.reset();
        } else if (resp.result == LinkResult::not_executed) {
          send(s, end); // restarted before it saw it: greeted, then asked again
        } else if (resp.result == LinkResult::uncertain) {
          s.update->lost(at_us(r.now_us));
          s.out.reset();
        }
      }
    }
    r.host_line.sent.clear();
    for (std::size_t l = 0; l < legs.size(); ++l) {
      Leg& s = state[l];
      if (s.out && r.now_us - s.sent_us > 30'000) {
        h.ends[legs[l][s.at].first].give_up();
        s.update->lost(at_us(r.now_us));
        s.out.reset();
      }
    }
  }
}

} // namespace

TEST_CASE("ota over the bus: twelve boards' whole updates, reboot and self-test included, in at most 1.3 times one leg's three") {
  Fleet one(1);
  const std::uint32_t t3 = update_all(one.s.r, one.s.h, one.legs);
  Fleet all(4);
  const std::uint32_t t12 = update_all(all.s.r, all.s.h, all.legs);
  for (int l = 0; l < 4; ++l) {
    CAPTURE(l);
    CHECK(all.s.r.leg[l]->hip.firmware == rigfw::OtaVersion{1, 1, 0});
    CHECK(all.s.r.leg[l]->joint1.firmware == rigfw::OtaVersion{1, 1, 0});
    CHECK(all.s.r.leg[l]->joint2.firmware == rigfw::OtaVersion{1, 1, 0});
  }
  CHECK(t12 <= 1.3 * t3);
  MESSAGE("whole updates over the bus: one leg's 3 boards in " << t3 / 1000.0 << " ms, all 12 in " << t12 / 1000.0 << " ms ("
                                                               << double(t12) / t3 << " times) of emulated time");
}

TEST_CASE("ota over WiFi: twelve boards fetching from the image servers at once, in at most 1.3 times one board's update") {
  // the boards fetch from ota-push's servers (one per image) over loopback TCP; the bus carries
  // ota_fetch, the polls, the reboots and the status. One board alone is the reference: a spring
  // joint (its self-test 1 s) and a hip/wheel board (2 s, at its 100 Hz), the slower of the two.
  const auto wifi = [](const rig::ota::ImageServer& s) {
    rig::ota::UpdateOptions o;
    o.wifi = rig::ota::FetchFrom{{127, 0, 0, 1}, s.port(), s.path()};
    return o;
  };
  Fleet one(1);
  const auto hip_image = one.legs[0][0].second, joint_image = one.legs[0][1].second;
  rig::ota::ImageServer hips(hip_image, "/hip.rigimg", {}), joints(joint_image, "/joint.rigimg", {});
  const std::uint32_t t_joint = update_all(one.s.r, one.s.h, {{one.legs[0][1]}}, {wifi(joints)});
  const std::uint32_t t_hip = update_all(one.s.r, one.s.h, {{one.legs[0][0]}}, {wifi(hips)});
  const std::uint64_t joint_bytes = joints.body_bytes(), hip_bytes = hips.body_bytes();
  // all twelve boards, each in a lane of its own
  Fleet all(4);
  std::vector<std::vector<std::pair<std::size_t, std::vector<std::uint8_t>>>> lanes;
  std::vector<rig::ota::UpdateOptions> options;
  for (const auto& leg : all.legs)
    for (std::size_t j = 0; j < 3; ++j) {
      lanes.push_back({leg[j]});
      options.push_back(wifi(j == 0 ? hips : joints));
    }
  const std::uint32_t t12 = update_all(all.s.r, all.s.h, lanes, options);
  for (int l = 0; l < 4; ++l) {
    CAPTURE(l);
    CHECK(all.s.r.leg[l]->hip.firmware == rigfw::OtaVersion{1, 1, 0});
    CHECK(all.s.r.leg[l]->joint1.firmware == rigfw::OtaVersion{1, 1, 0});
    CHECK(all.s.r.leg[l]->joint2.firmware == rigfw::OtaVersion{1, 1, 0});
  }
  const std::uint32_t t1 = std::max(t_joint, t_hip);
  CHECK(t12 <= 1.3 * t1);
  // every byte served once: no cuts on a clean link
  CHECK(joint_bytes == joint_image.size());
  CHECK(hip_bytes == hip_image.size());
  CHECK(joints.body_bytes() == 9 * joint_image.size());
  CHECK(hips.body_bytes() == 5 * hip_image.size());
  MESSAGE("ota over WiFi: one spring joint's whole update in " << t_joint / 1000.0 << " ms, one hip board's in " << t_hip / 1000.0
                                                               << " ms; all twelve boards at once in " << t12 / 1000.0 << " ms (" << double(t12) / t1
                                                               << " times the slower one) of emulated time");
}
