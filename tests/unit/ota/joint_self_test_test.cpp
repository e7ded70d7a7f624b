// The joint board's self-test after an update (rigfw/ota_self_test.hpp) on the emulated SAMD21 with
// a factory 1.0.0 image: a staged 1.1.0 boots on trial, runs its controller with its sensors
// answering and confirms itself; one whose encoder does not answer (the emulator's way of naming
// a version that fails) stays unconfirmed and the next boot brings 1.0.0 back; a parameter store
// the new image cannot read fails the test too. What the board's ota_status answers says each
// state (rigfw/ota_service.hpp). CI.
#include <doctest/doctest.h>

#include <cstdint>
#include <tuple>
#include <utility>

#include "joint/joint_app.hpp"
#include "joint/joint_params.hpp"
#include "rigfw/ota_self_test.hpp"
#include "ota/ota_board.hpp"
#include "rigfw/ota_service.hpp"
#include "righost/joint_host.hpp"

namespace {

const joint::ParamPlaces places = joint::param_places(rigfw::joint_ota_layout);

// what ota_status answers: the phase and both slots' versions
struct Slots {
  rigfw::BootPhase phase;
  rigfw::OtaVersion primary, secondary;
};
Slots status_of(ota_test::Board& b) {
  uint8_t out[rigfw::ota_slots_bytes];
  REQUIRE(rigfw::put_ota_slots(out, b.flash, b.layout, rigfw::OtaSelfTest{}) == rigfw::ota_slots_bytes);
  const auto version = [&](int k) {
    const uint8_t* p = out + 1 + 7 * k;
    return rigfw::OtaVersion{rigfw::detail::get_u16(p + 1), rigfw::detail::get_u16(p + 3), rigfw::detail::get_u16(p + 5)};
  };
  return {static_cast<rigfw::BootPhase>(out[0]), version(0), version(1)};
}

// one boot of the board and `seconds` of its app with the self-test; the boot's outcome and the
// test's end state. `encoders_answer` false: the version that fails its self-test.
std::pair<rigfw::BootResult, rigfw::SelfTestState> boot_and_run(ota_test::Board& b, double seconds, bool encoders_answer) {
  const rigfw::BootResult r = rigfw::boot(b.flash, b.layout, rigfw::OtaBoard::joint, b.verifier);
  righost::JointHost<double> host;
  host.link_encoder.answers = host.motor_encoder.answers = encoders_answer;
  host.link_encoder.zero = 4021; // the link encoder as the factory calibrated it (ota_board.hpp's settings)
  joint::ParamStore params = joint::make_param_store(places);
  const rigfw::ParamSource source = joint::load_params(params, b.flash, places);
  joint::Config<double> c;
  joint::apply_params(params, c);
  joint::App<double> app(c);
  rigfw::OtaStager stager(b.layout);
  rigfw::OtaSelfTest test(r.outcome == rigfw::BootOutcome::run_trial, joint::params_unreadable(b.flash, places, source));
  for (int ms = 0; ms < seconds * 1000; ++ms) {
    ++host.clock.now;
    if (app.tick(host.io)) test.step(app.telemetry(), stager, b.flash);
  }
  return {r, test.state()};
}

} // namespace

TEST_CASE("joint self-test: a new image on trial confirms itself once its controller has run with its sensors answering") {
  const auto old_image = ota_test::image_of(20000, {1, 0, 0}, 1);
  const auto new_image = ota_test::image_of(21000, {1, 1, 0}, 2);
  ota_test::Board b(old_image);
  rigfw::OtaCheck check;
  REQUIRE(b.stage(new_image, 232, false, check) == rigfw::OtaStageStatus::ok);
  CHECK(status_of(b).phase == rigfw::BootPhase::test_pending);
  CHECK(status_of(b).secondary == rigfw::OtaVersion{1, 1, 0});

  // half a second: on trial, not yet confirmed (a reset now would revert)
  auto [r, state] = boot_and_run(b, 0.5, true);
  CHECK(r.outcome == rigfw::BootOutcome::run_trial);
  CHECK(r.header.version == rigfw::OtaVersion{1, 1, 0});
  CHECK(state == rigfw::SelfTestState::running);
  CHECK(status_of(b).phase == rigfw::BootPhase::trial);
  CHECK(status_of(b).primary == rigfw::OtaVersion{1, 1, 0});
  CHECK(status_of(b).secondary == rigfw::OtaVersion{1, 0, 0});
  // that reset: the old image back
  std::tie(r, state) = boot_and_run(b, 0.1, true);
  CHECK(r.outcome == rigfw::BootOutcome::run_confirmed);
  CHECK(r.header.version == rigfw::OtaVersion{1, 0, 0});
  CHECK(state == rigfw::SelfTestState::not_on_trial);

  // again, and long enough: confirmed, and it stays
  REQUIRE(b.stage(new_image, 232, false, check) == rigfw::OtaStageStatus::ok);
  std::tie(r, state) = boot_and_run(b, 1.5, true);
  CHECK(r.outcome == rigfw::BootOutcome::run_trial);
  CHECK(state == rigfw::SelfTestState::passed);
  CHECK(status_of(b).phase == rigfw::BootPhase::idle);
  std::tie(r, state) = boot_and_run(b, 0.1, true);
  CHECK(r.outcome == rigfw::BootOutcome::run_confirmed);
  CHECK(r.header.version == rigfw::OtaVersion{1, 1, 0});
  // its parameters came through: the factory's settings, migrated by name
  joint::ParamStore params = joint::make_param_store(places);
  CHECK(joint::load_params(params, b.flash, places) == rigfw::ParamSource::migrated);
  CHECK(joint::param(params, joint::Param::link_zero_counts) == 4021.0f);
}

TEST_CASE("joint self-test: a version whose sensors do not answer, or that cannot read its parameters, is reverted at the next boot") {
  const auto old_image = ota_test::image_of(20000, {1, 0, 0}, 1);
  const auto bad_image = ota_test::image_of(21000, {1, 2, 0}, 3);
  {
    ota_test::Board b(old_image);
    rigfw::OtaCheck check;
    REQUIRE(b.stage(bad_image, 232, false, check) == rigfw::OtaStageStatus::ok);
    auto [r, state] = boot_and_run(b, 2.0, false);
    CHECK(r.outcome == rigfw::BootOutcome::run_trial);
    CHECK(state == rigfw::SelfTestState::failed);
    CHECK(status_of(b).phase == rigfw::BootPhase::trial); // still unconfirmed: ota-push status shows it
    std::tie(r, state) = boot_and_run(b, 0.1, true);
    CHECK(r.outcome == rigfw::BootOutcome::run_confirmed);
    CHECK(r.header.version == rigfw::OtaVersion{1, 0, 0});
    CHECK(status_of(b).phase == rigfw::BootPhase::idle);
    CHECK(status_of(b).secondary == rigfw::OtaVersion{1, 2, 0}); // the reverted image, kept aside
  }
  {
    ota_test::Board b(old_image);
    // a parameter page the new image cannot read (neither its layout nor the previous one's)
    b.flash.memory[places.page_a] = 0x00;
    b.flash.memory[places.settings_v1 + 9] ^= 0x40;
    rigfw::OtaCheck check;
    REQUIRE(b.stage(bad_image, 232, false, check) == rigfw::OtaStageStatus::ok);
    const auto [r, state] = boot_and_run(b, 2.0, true);
    CHECK(r.outcome == rigfw::BootOutcome::run_trial);
    CHECK(state == rigfw::SelfTestState::failed);
  }
}
