// The hip/wheel board on its leg bus (hip/hip_link.hpp over rigfw/link_port.hpp), in wire bytes
// from the main board's asking end, on the host hal with the SAMD21's emulated flash: its
// parameters as share/rig/hip-params.json describes them (kp is the hip position loop's, as
// `bus-send param get 'leg*.joint0.kp'` names it), set, taken at once, saved across a power cycle
// and refused while it runs; references answered with its state; the emergency stop puts both
// motors at 0 V at once, before its next control period; its watchdog holds it (wheel stopped)
// within its timeout plus one period when the references stop. CI.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "firmware/board_requests.hpp"
#include "hip/hip_link.hpp"
#include "rigfw/link_port.hpp"
#include "rigfw/ota_flash_layout.hpp"
#include "righost/emulated_samd21_flash.hpp"
#include "righost/sodium_verifier.hpp"
#include "righost/hip_host.hpp"
#include "righost/host_io.hpp"

using leg_bus_test::Master;
using leg_bus_test::set_bytes;
using rigfw::Fault;
using rigfw::LinkResult;
using rigfw::MessageId;

namespace {

constexpr std::uint32_t page_a = rigfw::joint_ota_layout.parameters + rigfw::joint_ota_layout.row_bytes;
constexpr std::uint32_t page_b = page_a + rigfw::joint_ota_layout.row_bytes;

struct Board {
  righost::HipHost<float> host;
  righost::Serial bus;
  hip::ParamStore params = hip::make_param_store(page_a, page_b);
  rigfw::ParamSource source;
  rigfw::OtaTransfer ota{rigfw::joint_ota_layout};
  righost::SodiumVerifier verifier;
  hip::App<float> app;
  hip::HipLink<float> link;
  rigfw::LinkPort port;

  Board(righost::EmulatedSamd21Flash& f, std::uint16_t session)
      : source(params.load(f)), app(configured(params)), link(app, host.io, params, f, ota, verifier, {2, 0, 1}),
        port(hip::link_address(params), session) {}

  static hip::Config<float> configured(const hip::ParamStore& p) {
    hip::Config<float> c;
    hip::apply_params(p, c);
    return c;
  }
  // the app's control periods for `ms` milliseconds (its clock in ms, its period 10 ms)
  void run_for(std::uint32_t ms) {
    for (std::uint32_t k = 0; k < ms; ++k) {
      ++host.clock.now;
      app.tick(host.io);
    }
  }
};

std::vector<std::uint8_t> reference(std::uint8_t leg, rigfw::LegMode mode, float hip_rad, float wheel_rad_s) {
  std::vector<std::uint8_t> p(rigfw::reference_message_bytes);
  rigfw::encode(rigfw::HipReference<float>{{leg, rigfw::hip_board}, mode, hip_rad, wheel_rad_s}, p.data());
  return p;
}

} // namespace

TEST_CASE("hip link: the parameters are share/rig/hip-params.json's; kp is the hip loop's, set, kept and refused while running") {
  righost::EmulatedSamd21Flash flash;
  {
    Board b(flash, 5);
    CHECK(b.source == rigfw::ParamSource::defaults);
    CHECK(b.port.endpoint().address() == rigfw::leg_board_address(0, 0));
    Master m(b.port.endpoint().address());
    m.greet(b);
    leg_bus_test::check_description(m, b, leg_bus_test::description("hip"), hip::param_layout.layout, hip::param_count);
    // the defaults are the app's own Config (from LWR.xml), so a board with no saved copy runs as the simulator's
    const hip::Config<float> app_defaults;
    CHECK(b.app.config().hip_pid.kp == app_defaults.hip_pid.kp);
    CHECK(b.app.config().hip_pid.kd == app_defaults.hip_pid.kd);
    CHECK(b.app.config().wheel_pid.ki == app_defaults.wheel_pid.ki);
    CHECK(b.app.config().wheel_counts_per_turn == doctest::Approx(app_defaults.wheel_counts_per_turn));
    CHECK(hip::param(b.params, hip::Param::control_period_us) == float(b.app.config().period_us));

    REQUIRE(m.ask(b, MessageId::param_set, set_bytes(hip::Param::kp, 6.5f)).result == LinkResult::done);
    CHECK(b.app.config().hip_pid.kp == 6.5f);
    CHECK(m.ask(b, MessageId::param_set, set_bytes(hip::Param::control_period_us, 5000)).fault == Fault::read_only);
    CHECK(m.ask(b, MessageId::param_set, set_bytes(hip::Param::kp, -1)).fault == Fault::out_of_range);
    REQUIRE(m.ask(b, MessageId::param_save).result == LinkResult::done);

    REQUIRE(m.ask(b, MessageId::hip_reference, reference(0, rigfw::LegMode::run, 0.1f, 2.0f)).result == LinkResult::done);
    b.run_for(20);
    REQUIRE(b.app.state() == rigfw::BoardState::running);
    const auto r = m.ask(b, MessageId::param_set, set_bytes(hip::Param::kp, 7));
    CHECK(r.fault == Fault::refused_in_state);
    CHECK(r.detail == static_cast<std::uint8_t>(rigfw::BoardState::running));
  }
  Board again(flash, 6);
  CHECK(again.source == rigfw::ParamSource::flash);
  CHECK(again.app.config().hip_pid.kp == 6.5f);
}

TEST_CASE("hip link: references come back as the board's state; the stop is 0 V at once; the watchdog holds") {
  righost::EmulatedSamd21Flash flash;
  Board b(flash, 5);
  Master m(b.port.endpoint().address());
  m.greet(b);
  CHECK(m.ask(b, MessageId::hip_reference, reference(1, rigfw::LegMode::run, 0.1f, 2.0f)).fault == Fault::bad_payload);

  // running, both motors driven; the hip's reference far enough that its smoothing (3 rad/s) is still moving
  for (int k = 0; k < 10; ++k) {
    REQUIRE(m.ask(b, MessageId::hip_reference, reference(0, rigfw::LegMode::run, 2.0f, 5.0f)).result == LinkResult::done);
    b.run_for(10);
  }
  rigfw::HipState<float> s;
  REQUIRE(rigfw::decode(m.payload.data(), m.payload.size(), s));
  CHECK(s.state == rigfw::BoardState::running);
  CHECK(s.from.leg == 0);
  CHECK(b.host.wheel_motor.enable);

  // the references stop: hold (the wheel stopped) within the 100 ms timeout plus one 10 ms period
  std::uint32_t waited = 0;
  while (!b.app.telemetry().reference_timed_out && waited < 1000) {
    b.run_for(1);
    ++waited;
  }
  CHECK(b.app.telemetry().reference_timed_out);
  // from the last reference's arrival, 10 ms before the wait began: past the timeout, within one period more
  CHECK(waited + 10 > 100);
  CHECK(waited + 10 <= 100 + 10);
  CHECK(b.app.telemetry().mode == rigfw::LegMode::hold);
  // hold: the hip's smoothed reference stays where it is (the wheel's speed loop runs at 0)
  const float held = b.app.telemetry().hip_smoothed_rad;
  CHECK(held < 1.0f);
  b.run_for(100);
  CHECK(b.app.telemetry().hip_smoothed_rad == held);
  // a reference resumes it
  REQUIRE(m.ask(b, MessageId::hip_reference, reference(0, rigfw::LegMode::run, 0.3f, 5.0f)).result == LinkResult::done);
  b.run_for(10);
  CHECK_FALSE(b.app.telemetry().reference_timed_out);
  CHECK(b.app.telemetry().mode == rigfw::LegMode::run);

  // the stop: both drivers off before any further period runs, then EMERGENCY, latched
  CHECK(m.ask(b, MessageId::emergency_stop, {}, false).result == LinkResult::none);
  CHECK(m.frames == 0); // not answered
  CHECK_FALSE(b.host.hip_motor.enable);
  CHECK_FALSE(b.host.wheel_motor.enable);
  b.run_for(10);
  CHECK(b.app.state() == rigfw::BoardState::emergency);
  REQUIRE(m.ask(b, MessageId::hip_reference, reference(0, rigfw::LegMode::run, 0.3f, 5.0f)).result == LinkResult::done);
  b.run_for(30);
  CHECK(b.app.state() == rigfw::BoardState::emergency);
  CHECK_FALSE(b.host.wheel_motor.enable);
  REQUIRE(m.ask(b, MessageId::reset).result == LinkResult::done);
  b.run_for(10);
  CHECK(b.app.state() == rigfw::BoardState::idle);
}

TEST_CASE("hip link: identity and the hip encoder's zero") {
  righost::EmulatedSamd21Flash flash;
  {
    Board b(flash, 5);
    Master m(b.port.endpoint().address());
    m.greet(b);
    REQUIRE(m.ask(b, MessageId::identity_get).result == LinkResult::done);
    CHECK(m.payload == std::vector<std::uint8_t>{0, 0, 2, 0, 1, static_cast<std::uint8_t>(rigfw::schema_hash),
                                                  static_cast<std::uint8_t>(rigfw::schema_hash >> 8),
                                                  static_cast<std::uint8_t>(rigfw::schema_hash >> 16),
                                                  static_cast<std::uint8_t>(rigfw::schema_hash >> 24)});
    CHECK(m.ask(b, MessageId::identity_set, {3, 1}).fault == Fault::bad_payload); // a hip board is joint 0
    REQUIRE(m.ask(b, MessageId::identity_set, {3, 0}).result == LinkResult::done);

    b.host.hip_encoder.angle_rad = 1.2;
    std::uint32_t counts = 0;
    REQUIRE(b.host.hip_encoder.read(counts));
    CHECK(m.ask(b, MessageId::encoder_calibrate, {1}).fault == Fault::bad_payload); // no motor-side encoder
    REQUIRE(m.ask(b, MessageId::encoder_calibrate, {0}).result == LinkResult::done);
    CHECK(rigfw::bits_float(rigfw::detail::get_u32(m.payload.data())) == float(counts));
    b.run_for(20);
    CHECK(std::abs(b.app.telemetry().hip_rad) < 1e-6f);
  }
  Board after(flash, 6);
  CHECK(after.port.endpoint().address() == rigfw::leg_board_address(3, 0));
}
