// The joint board on its leg bus (joint/joint_link.hpp over rigfw/link_port.hpp): the main board's
// asking end (rigfw/link_requester.hpp) talks to a joint app on the host hal with the SAMD21's
// emulated flash, in bytes on the wire: its parameters as share/rig/joint-params.json describes
// them (names, defaults, access, limits), set and saved across a power cycle, refused while it
// runs; references answered with its state, the stop and the reset, its identity and its
// encoders' calibration; a layout-1 record migrated; the reference watchdog from its parameter.
// CI.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "firmware/board_requests.hpp"
#include "joint/joint_link.hpp"
#include "rigfw/link_port.hpp"
#include "righost/emulated_samd21_flash.hpp"
#include "righost/sodium_verifier.hpp"
#include "righost/host_io.hpp"
#include "righost/joint_host.hpp"

using rigfw::Fault;
using rigfw::LinkResult;
using rigfw::MessageId;
using leg_bus_test::Master;
using leg_bus_test::set_bytes;

namespace {

const joint::ParamPlaces places = joint::param_places(rigfw::joint_ota_layout);
constexpr rigfw::OtaVersion firmware{1, 4, 0};

// one joint board as it boots: its parameters from flash, the app configured from them, its port
// at the address its identity gives
struct Board {
  righost::JointHost<float> host;
  righost::Serial bus;
  righost::EmulatedSamd21Flash& flash;
  joint::ParamStore params = joint::make_param_store(places);
  rigfw::ParamSource source;
  rigfw::OtaTransfer ota{rigfw::joint_ota_layout};
  righost::SodiumVerifier verifier;
  joint::App<float> app;
  joint::JointLink<float> link;
  rigfw::LinkPort port;

  Board(righost::EmulatedSamd21Flash& f, uint16_t session)
      : flash(f), source(joint::load_params(params, f, places)), app(configured(params)),
        link(app, host.io, params, f, ota, verifier, firmware), port(joint::link_address(params), session) {}

  static joint::Config<float> configured(const joint::ParamStore& p) {
    joint::Config<float> c;
    joint::apply_params(p, c);
    return c;
  }
};

std::vector<uint8_t> reference(uint8_t leg, uint8_t joint, rigfw::LegMode mode, float theta) {
  std::vector<uint8_t> p(rigfw::reference_message_bytes);
  rigfw::encode(rigfw::JointReference<float>{{leg, joint}, mode, theta, 0.0f}, p.data());
  return p;
}

// the app's control periods for `ms` milliseconds (its clock in ms, its period 5 ms)
void run_for(Board& b, uint32_t ms) {
  for (uint32_t k = 0; k < ms; ++k) {
    ++b.host.clock.now;
    b.app.tick(b.host.io);
  }
}

} // namespace

TEST_CASE("joint link: the parameters are share/rig/joint-params.json's, listed, read and typed over the bus") {
  righost::EmulatedSamd21Flash flash;
  Board b(flash, 7);
  CHECK(b.source == rigfw::ParamSource::defaults);
  Master m(b.port.endpoint().address());
  m.greet(b);
  leg_bus_test::check_description(m, b, leg_bus_test::description("joint"), joint::param_layout.layout, joint::param_count);
  // the firmware's own period is the one the description reports
  CHECK(joint::param(b.params, joint::Param::control_period_us) == float(b.app.config().period_us));
}

TEST_CASE("joint link: a set is checked, taken at once, saved, and loaded at the next boot") {
  righost::EmulatedSamd21Flash flash;
  {
    Board b(flash, 7);
    Master m(b.port.endpoint().address());
    m.greet(b);
    const auto bad = m.ask(b, MessageId::param_set, set_bytes(joint::Param::spring_extension_max, 2.0f));
    CHECK(bad.result == LinkResult::refused);
    CHECK(bad.fault == Fault::out_of_range);
    CHECK(bad.detail == joint::Param::spring_extension_max);
    const auto nan = m.ask(b, MessageId::param_set, set_bytes(joint::Param::k_integral, std::nanf("")));
    CHECK(nan.fault == Fault::out_of_range);
    const auto ro = m.ask(b, MessageId::param_set, set_bytes(joint::Param::leg, 2.0f));
    CHECK(ro.fault == Fault::read_only);
    CHECK(m.ask(b, MessageId::param_set, set_bytes(joint::Param::k_theta_j, -153.2865f)).result == LinkResult::done);
    CHECK(m.ask(b, MessageId::param_set, set_bytes(joint::Param::reference_timeout_ms, 40.0f)).result == LinkResult::done);
    // the app runs the new values before any save
    CHECK(b.app.config().gains.K_state[0] == -153.2865f);
    CHECK(b.app.config().reference_timeout_us == 40000u);
    REQUIRE(m.ask(b, MessageId::param_save).result == LinkResult::done);
    // set after the save: lost with the power
    CHECK(m.ask(b, MessageId::param_set, set_bytes(joint::Param::k_omega_j, 4.22f)).result == LinkResult::done);
  }
  Board again(flash, 8);
  CHECK(again.source == rigfw::ParamSource::flash);
  CHECK(joint::param(again.params, joint::Param::k_theta_j) == -153.2865f);
  CHECK(joint::param(again.params, joint::Param::reference_timeout_ms) == 40.0f);
  CHECK(joint::param(again.params, joint::Param::k_omega_j) == 0.0f);
  CHECK(again.app.config().gains.K_state[0] == -153.2865f);
}

TEST_CASE("joint link: references start the joint and are answered with its state; changes wait until it stops") {
  righost::EmulatedSamd21Flash flash;
  Board b(flash, 7);
  Master m(b.port.endpoint().address());
  m.greet(b);
  const rigfw::Identity me = b.link.identity();
  REQUIRE(me.joint == 1);
  // another joint's reference is not this board's
  CHECK(m.ask(b, MessageId::joint_reference, reference(me.leg, 2, rigfw::LegMode::run, 0.1f)).fault == Fault::bad_payload);
  CHECK(b.app.state() == rigfw::BoardState::idle);

  // the first starts it; entering RUNNING it holds where it is (joint_app.hpp), and follows the next
  b.host.link_encoder.angle_rad = b.host.motor_encoder.angle_rad = 0.05;
  const auto r = m.ask(b, MessageId::joint_reference, reference(me.leg, me.joint, rigfw::LegMode::run, 0.2f));
  REQUIRE(r.result == LinkResult::done);
  CHECK(r.id == MessageId::joint_state);
  run_for(b, 10);
  CHECK(b.app.state() == rigfw::BoardState::running);
  CHECK(b.app.telemetry().theta_ref_rad == doctest::Approx(0.05).epsilon(1e-3));
  REQUIRE(m.ask(b, MessageId::joint_reference, reference(me.leg, me.joint, rigfw::LegMode::run, 0.2f)).result == LinkResult::done);
  run_for(b, 10);
  CHECK(b.app.telemetry().theta_ref_rad == 0.2f);
  rigfw::JointState<float> s;
  REQUIRE(m.ask(b, MessageId::joint_reference, reference(me.leg, me.joint, rigfw::LegMode::hold, 0.5f)).result == LinkResult::done);
  REQUIRE(rigfw::decode(m.payload.data(), m.payload.size(), s));
  CHECK(s.state == rigfw::BoardState::running);
  CHECK(s.from.leg == me.leg);
  CHECK(s.from.joint == me.joint);
  CHECK(b.app.telemetry().theta_ref_rad == 0.2f); // hold: where the last reference put it

  const auto set = m.ask(b, MessageId::param_set, set_bytes(joint::Param::k_theta_j, 1.0f));
  CHECK(set.fault == Fault::refused_in_state);
  CHECK(set.detail == static_cast<uint8_t>(rigfw::BoardState::running));
  CHECK(m.ask(b, MessageId::param_save).fault == Fault::refused_in_state);
  CHECK(m.ask(b, MessageId::encoder_calibrate, {255}).fault == Fault::refused_in_state);
  CHECK(flash.erases == 0);

  // the stop, wanting no answer (as the main board sends it): latched until a reset
  CHECK(m.ask(b, MessageId::emergency_stop, {}, false).result == LinkResult::none);
  CHECK(m.frames == 0); // not answered
  CHECK(b.app.state() == rigfw::BoardState::emergency);
  CHECK(m.ask(b, MessageId::joint_reference, reference(me.leg, me.joint, rigfw::LegMode::run, 0.2f)).result == LinkResult::done);
  run_for(b, 20);
  CHECK(b.app.state() == rigfw::BoardState::emergency);
  CHECK(m.ask(b, MessageId::reset).result == LinkResult::done);
  CHECK(b.app.state() == rigfw::BoardState::idle);
  CHECK(m.ask(b, MessageId::param_set, set_bytes(joint::Param::k_theta_j, 1.0f)).result == LinkResult::done);
}

TEST_CASE("joint link: the watchdog's timeout is its parameter") {
  righost::EmulatedSamd21Flash flash;
  Board b(flash, 7);
  REQUIRE(b.app.config().reference_timeout_us == 100000u); // the description's default, 100 ms
  Master m(b.port.endpoint().address());
  m.greet(b);
  const rigfw::Identity me = b.link.identity();
  for (int k = 0; k < 10; ++k) {
    REQUIRE(m.ask(b, MessageId::joint_reference, reference(me.leg, me.joint, rigfw::LegMode::run, 0.1f)).result == LinkResult::done);
    run_for(b, 10);
  }
  CHECK_FALSE(b.app.telemetry().reference_timed_out);
  // from the last reference's arrival, 10 ms before the wait began: past the timeout, within one
  // 5 ms control period more
  uint32_t waited = 0;
  while (!b.app.telemetry().reference_timed_out && waited < 1000) {
    run_for(b, 1);
    ++waited;
  }
  CHECK(waited + 10 > 100);
  CHECK(waited + 10 <= 100 + 5);
  CHECK(b.app.telemetry().reference_timeouts == 1);
  CHECK(b.app.telemetry().theta_ref_rad == doctest::Approx(b.app.telemetry().theta_j_rad)); // the hold: where it is
}

TEST_CASE("joint link: identity, set once and kept, moves the board to its new address") {
  righost::EmulatedSamd21Flash flash;
  {
    Board b(flash, 7);
    CHECK(b.port.endpoint().address() == rigfw::leg_board_address(0, 1));
    Master m(b.port.endpoint().address());
    m.greet(b);
    REQUIRE(m.ask(b, MessageId::identity_get).result == LinkResult::done);
    REQUIRE(m.payload.size() == rigfw::identity_bytes);
    CHECK(m.payload[0] == 0);
    CHECK(m.payload[1] == 1);
    CHECK(m.payload[2] == 1);
    CHECK(m.payload[3] == 4);
    CHECK(m.payload[4] == 0);
    CHECK(rigfw::detail::get_u32(m.payload.data() + 5) == rigfw::schema_hash);
    CHECK(m.ask(b, MessageId::identity_set, {4, 1}).fault == Fault::bad_payload);
    CHECK(m.ask(b, MessageId::identity_set, {2, 0}).fault == Fault::bad_payload); // joint 0 is the hip board
    REQUIRE(m.ask(b, MessageId::identity_set, {2, 2}).result == LinkResult::done);
    // until its next start it is the board it was: its references, its identity
    REQUIRE(m.ask(b, MessageId::identity_get).result == LinkResult::done);
    CHECK(m.payload[0] == 0);
    CHECK(m.payload[1] == 1);
    CHECK(m.ask(b, MessageId::joint_reference, reference(0, 1, rigfw::LegMode::run, 0.1f)).result == LinkResult::done);
  }
  Board after(flash, 8);
  CHECK(after.port.endpoint().address() == rigfw::leg_board_address(2, 2));
  CHECK(after.link.identity().leg == 2);
  CHECK(after.link.identity().joint == 2);
}

TEST_CASE("joint link: the encoders' present readings become their zeros") {
  righost::EmulatedSamd21Flash flash;
  Board b(flash, 7);
  b.host.link_encoder.angle_rad = 0.75;
  b.host.motor_encoder.angle_rad = -0.5;
  uint32_t link_counts = 0, motor_counts = 0;
  REQUIRE(b.host.link_encoder.read(link_counts));
  REQUIRE(b.host.motor_encoder.read(motor_counts));
  Master m(b.port.endpoint().address());
  m.greet(b);
  CHECK(m.ask(b, MessageId::encoder_calibrate, {3}).fault == Fault::bad_payload);
  REQUIRE(m.ask(b, MessageId::encoder_calibrate, {255}).result == LinkResult::done);
  REQUIRE(m.payload.size() == rigfw::encoder_offsets_bytes);
  CHECK(rigfw::bits_float(rigfw::detail::get_u32(m.payload.data())) == float(link_counts));
  CHECK(rigfw::bits_float(rigfw::detail::get_u32(m.payload.data() + 4)) == float(motor_counts));
  run_for(b, 10);
  CHECK(std::abs(b.app.telemetry().theta_j_rad) < 1e-6f);
  CHECK(std::abs(b.app.telemetry().theta_m_rad) < 1e-6f);
  // an encoder that does not answer
  b.host.motor_encoder.answers = false;
  const auto failed = m.ask(b, MessageId::encoder_calibrate, {1});
  CHECK(failed.fault == Fault::calibration_failed);
  CHECK(failed.detail == 1);
}

TEST_CASE("joint link: a board with only the layout-1 record migrates it by name") {
  righost::EmulatedSamd21Flash flash;
  joint::Settings old;
  old.leg = 3;
  old.joint = 2;
  old.link_zero_counts = 4021;
  old.motor_zero_counts = 99999; // outside the 14-bit limit: the default stays
  old.K_state[0] = -153.2865f;
  old.K_integral = -1010.9695f;
  REQUIRE(joint::store_settings(flash, places.settings_v1, old) == righal::FlashResult::ok);
  {
    Board b(flash, 7);
    CHECK(b.source == rigfw::ParamSource::migrated);
    CHECK(b.port.endpoint().address() == rigfw::leg_board_address(3, 2));
    CHECK(joint::param(b.params, joint::Param::link_zero_counts) == 4021.0f);
    CHECK(joint::param(b.params, joint::Param::motor_zero_counts) == 0.0f);
    CHECK(b.app.config().gains.K_integral == -1010.9695f);
    CHECK(b.app.config().spring_extension_max_rad == 0.35f);
    REQUIRE(b.params.save(flash) == righal::FlashResult::ok);
  }
  Board after(flash, 8);
  CHECK(after.source == rigfw::ParamSource::flash);
  CHECK(joint::param(after.params, joint::Param::k_theta_j) == -153.2865f);
}

TEST_CASE("joint link: a save over the bus cut at every flash operation boots with the old copy or the new, never a mix") {
  // the values before (saved once) and the values the cut save carries
  const auto configure = [](Board& b, Master& m, float k) {
    REQUIRE(m.ask(b, MessageId::param_set, set_bytes(joint::Param::k_theta_j, k)).result == LinkResult::done);
    REQUIRE(m.ask(b, MessageId::param_set, set_bytes(joint::Param::k_integral, 10 * k)).result == LinkResult::done);
    REQUIRE(m.ask(b, MessageId::param_set, set_bytes(joint::Param::supply_V, 6 + k)).result == LinkResult::done);
  };
  righost::EmulatedSamd21Flash base;
  {
    Board b(base, 7);
    Master m(b.port.endpoint().address());
    m.greet(b);
    configure(b, m, 1);
    REQUIRE(m.ask(b, MessageId::param_save).result == LinkResult::done);
  }
  // how many flash operations a whole second save takes
  std::uint64_t operations = 0;
  {
    righost::EmulatedSamd21Flash f = base;
    const std::uint64_t before = f.operations();
    Board b(f, 8);
    Master m(b.port.endpoint().address());
    m.greet(b);
    configure(b, m, 2);
    REQUIRE(m.ask(b, MessageId::param_save).result == LinkResult::done);
    operations = f.operations() - before;
  }
  REQUIRE(operations >= 3); // an erase, the record's writes, its CRC last
  int tried = 0, old_copies = 0, new_copies = 0;
  for (const bool tear : {false, true})
    for (std::int64_t cut = 0; cut <= static_cast<std::int64_t>(operations); ++cut) {
      CAPTURE(cut);
      CAPTURE(tear);
      righost::EmulatedSamd21Flash f = base;
      {
        Board b(f, 9);
        Master m(b.port.endpoint().address());
        m.greet(b);
        configure(b, m, 2);
        f.operations_before_cut = cut;
        f.tear_cut_operation = tear;
        const auto r = m.ask(b, MessageId::param_save);
        if (cut < static_cast<std::int64_t>(operations)) {
          CHECK(r.fault == Fault::flash_failed);
        } else {
          CHECK(r.result == LinkResult::done);
        }
      }
      f.power_on();
      Board after(f, 10);
      REQUIRE(after.source == rigfw::ParamSource::flash);
      const float k = joint::param(after.params, joint::Param::k_theta_j);
      CHECK((k == 1.0f || k == 2.0f));
      CHECK(joint::param(after.params, joint::Param::k_integral) == 10 * k);
      CHECK(joint::param(after.params, joint::Param::supply_V) == 6 + k);
      ++tried;
      (k == 1.0f ? old_copies : new_copies) += 1;
    }
  CHECK(tried == 2 * (static_cast<int>(operations) + 1));
  CHECK(old_copies > 0);
  CHECK(new_copies >= 2); // the save that was not cut, torn or not
  MESSAGE("cut points tried: " << tried << " (" << operations << " flash operations a save)");
}
