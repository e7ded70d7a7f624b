// One board's update as the host runs it (rig/ota/board_update.hpp), fed the board's answers by
// hand on a made-up clock: a self-test that never ends and a fetch that stops moving are given up
// at --boot-wait; an answer that shows the update done counts even when it comes after the wait.
// CI.
#include <doctest/doctest.h>

#include "rig/ota/board_update.hpp"
#include "rig/ota/image_file.hpp"
#include "rigfw/frame.hpp"
#include "rigfw/ota_fetch.hpp"
#include "rigfw/ota_service.hpp"

namespace {

using Clock = rig::ota::BoardUpdate::Clock;
using rigfw::BootPhase;
using rigfw::MessageId;
using rigfw::SelfTestState;

Clock::time_point at_s(double s) { return Clock::time_point(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s))); }

// ota_slots: the phase, both slots' versions (1.x.0), the self-test
rig::bus::LinkReply slots(BootPhase phase, std::uint16_t primary_minor, std::uint16_t secondary_minor, SelfTestState test) {
  std::vector<std::uint8_t> p(rigfw::ota_slots_bytes, 0);
  p[0] = static_cast<std::uint8_t>(phase);
  const auto put = [&](std::size_t at, std::uint16_t minor) {
    p[at] = 1;
    rigfw::detail::put_u16(p.data() + at + 1, 1);
    rigfw::detail::put_u16(p.data() + at + 3, minor);
  };
  put(1, primary_minor);
  put(8, secondary_minor);
  p[15] = static_cast<std::uint8_t>(test);
  return {MessageId::ota_slots, p};
}

struct Image {
  std::vector<std::uint8_t> bytes = rig::ota::pack_image(std::vector<std::uint8_t>(5000, 7), rigfw::OtaBoard::joint, {1, 4, 0}, std::nullopt);
  rigfw::OtaHeader header;
  Image() { REQUIRE(rigfw::decode_ota_header(bytes.data(), header) == rigfw::OtaHeaderStatus::ok); }
};

} // namespace

TEST_CASE("board update: a self-test that never ends is given up at the wait's end; a late answer that shows it done counts") {
  const Image image;
  rig::ota::UpdateOptions o;
  o.boot_wait = std::chrono::duration<double>(10);
  // a run that finds 1.4.0 on trial takes it up; its test runs on and on
  rig::ota::BoardUpdate stuck(image.bytes, image.header, o);
  double t = 0;
  REQUIRE(stuck.next(at_s(t))->id == MessageId::ota_status);
  stuck.answered(slots(BootPhase::trial, 4, 0, SelfTestState::running), at_s(t));
  REQUIRE(stuck.stage() == rig::ota::BoardUpdate::Stage::trial);
  for (t = 0.1; !stuck.ended() && t < 30; t += 0.1)
    if (stuck.next(at_s(t))) stuck.answered(slots(BootPhase::trial, 4, 0, SelfTestState::running), at_s(t));
  CHECK(stuck.result() == rig::ota::BoardUpdate::Result::failed);
  CHECK(t == doctest::Approx(10).epsilon(0.02));
  CHECK(stuck.message().find("no end of the self-test within 10 s") != std::string::npos);
  // the same, its answer of success coming after the wait
  rig::ota::BoardUpdate late(image.bytes, image.header, o);
  late.answered(slots(BootPhase::trial, 4, 0, SelfTestState::running), at_s(0));
  REQUIRE(late.next(at_s(11)).has_value());
  late.answered(slots(BootPhase::idle, 4, 0, SelfTestState::passed), at_s(11));
  CHECK(late.result() == rig::ota::BoardUpdate::Result::updated);
}

TEST_CASE("board update: over WiFi, a fetch that stops moving is given up at the wait's end") {
  const Image image;
  rig::ota::UpdateOptions o;
  o.boot_wait = std::chrono::duration<double>(5);
  o.wifi = rig::ota::FetchFrom{{127, 0, 0, 1}, 8080, "/joint-1.4.0.rigimg"};
  rig::ota::BoardUpdate u(image.bytes, image.header, o);
  u.answered(slots(BootPhase::idle, 0, 0, SelfTestState::not_on_trial), at_s(0));
  const auto fetch = u.next(at_s(0));
  REQUIRE(fetch->id == MessageId::ota_fetch);
  CHECK(fetch->payload.size() == rigfw::ota_fetch_fixed_bytes + 19);
  rig::bus::LinkReply started{MessageId::ota_progress, std::vector<std::uint8_t>(rigfw::ota_progress_bytes, 0)};
  u.answered(started, at_s(0));
  REQUIRE(u.stage() == rig::ota::BoardUpdate::Stage::fetch);
  // the board says it fetches, at offset 1000, and never goes on
  rigfw::OtaFetchReport r;
  r.state = rigfw::OtaFetchState::fetching;
  r.next_offset = 1000;
  r.cuts = 3;
  std::vector<std::uint8_t> state(rigfw::ota_fetch_state_bytes);
  rigfw::put_fetch_report(state.data(), r);
  double t = 0.1;
  for (; !u.ended() && t < 20; t += 0.1)
    if (const auto q = u.next(at_s(t))) {
      REQUIRE(q->id == MessageId::ota_fetch_status);
      u.answered({MessageId::ota_fetch_state, state}, at_s(t));
    }
  CHECK(u.result() == rig::ota::BoardUpdate::Result::failed);
  CHECK(t == doctest::Approx(5.2).epsilon(0.05));
  CHECK(u.message().find("made no progress in 5 s (at offset 1000, 3 connections cut)") != std::string::npos);
  CHECK(u.offset() == 1000);
}
