#pragma once
// A leg board's self-test after an update (doc/design.md, OTA: MCUboot's test, confirm or
// revert), for the joint and the hip/wheel boards alike. A new image boots on trial and confirms
// itself once it has shown that it works:
//   - its parameters load: a copy of this layout or the previous one was found, or the parameter
//     area is blank (a board never configured); a store it cannot read fails the test;
//   - its controller runs: `periods` control periods (1 s at the joint's 200 Hz, 2 s at the hip's);
//   - its sensors answer: no fault latched meanwhile (a dead encoder, a switch, the spring).
// Then it confirms through the stager (a flash write, done once), unless the update asked the host
// to confirm (ota-push --no-confirm: the journal's test_requested says so): then it waits on trial,
// passed, for ota_confirm. A failed test leaves the image unconfirmed: the board goes on as the
// main board tells it, and its next boot (ota_reboot, a reset) reverts to the old image. Not on
// trial (a confirmed image), the test does nothing.
#include <stdint.h>

#include <stddef.h>

#include "rigfw/leg_fault.hpp"
#include "rigfw/ota_stager.hpp"
#include "rigfw/param_store.hpp"
#include "righal/flash.hpp"

namespace rigfw {

enum class SelfTestState : uint8_t {
  not_on_trial = 0, //!< a confirmed image: nothing to do
  running = 1,      //!< on trial, the periods not run yet
  passed = 2,       //!< confirmed
  failed = 3,       //!< not confirmed: the next boot reverts (why: failure())
  awaiting_confirm = 4, //!< passed, left on trial for the host's ota_confirm
};

//! The state's name, for messages and ota-push status.
constexpr const char* self_test_state_name(SelfTestState s) {
  switch (s) {
    case SelfTestState::not_on_trial: return "none";
    case SelfTestState::running: return "running";
    case SelfTestState::passed: return "passed";
    case SelfTestState::failed: return "failed";
    case SelfTestState::awaiting_confirm: return "awaiting_confirm";
  }
  return "unknown";
}

enum class SelfTestFailure : uint8_t { none = 0, parameters = 1, fault = 2, confirm = 3 };

//! Why a self-test failed, for messages.
constexpr const char* self_test_failure_name(SelfTestFailure f) {
  switch (f) {
    case SelfTestFailure::none: return "none";
    case SelfTestFailure::parameters: return "its parameters did not load";
    case SelfTestFailure::fault: return "a fault latched (a sensor did not answer)";
    case SelfTestFailure::confirm: return "its confirm was not written";
  }
  return "unknown";
}

//! True when the parameter area holds something at the `count` offsets `places` (the store's
//! pages, an older layout's record) that the board's load could not read: not blank, yet the
//! defaults were taken.
inline bool params_unreadable(righal::Flash& flash, const uint32_t* places, size_t count, ParamSource source) {
  if (source != ParamSource::defaults) return false;
  for (size_t k = 0; k < count; ++k) {
    const uint32_t at = places[k];
    uint8_t head[8];
    if (flash.read(at, head, sizeof head) != righal::FlashResult::ok) return true;
    for (uint8_t b : head)
      if (b != 0xFF) return true;
  }
  return false;
}

class OtaSelfTest {
 public:
  //! No image on trial: nothing to test.
  OtaSelfTest() : OtaSelfTest(false, false) {}
  //! The test of a boot that ran the image `on_trial` (rigfw::BootOutcome::run_trial), whose
  //! parameters loaded `unreadable` or not (params_unreadable()); `host_confirms`: the journal's
  //! BootState::host_confirms (a pass then waits for ota_confirm).
  OtaSelfTest(bool on_trial, bool params_unreadable, uint32_t periods = 200, bool host_confirms = false)
      : state_(on_trial ? SelfTestState::running : SelfTestState::not_on_trial), periods_(periods), host_confirms_(host_confirms) {
    if (on_trial && params_unreadable) fail(SelfTestFailure::parameters);
  }

  //! After each period of the app: `tel` is its telemetry (its `fault`, a LegFault, and its
  //! `periods`); confirms through `stager` when the periods have passed.
  template <class Telemetry>
  SelfTestState step(const Telemetry& tel, OtaStager& stager, righal::Flash& flash) {
    if (state_ != SelfTestState::running) return state_;
    if (tel.fault != LegFault::none) {
      fail(SelfTestFailure::fault);
      return state_;
    }
    if (!started_) {
      started_ = true;
      first_period_ = tel.periods;
    }
    if (tel.periods - first_period_ < periods_) return state_;
    if (host_confirms_) state_ = SelfTestState::awaiting_confirm;
    else if (stager.confirm(flash) == OtaStageStatus::ok) state_ = SelfTestState::passed;
    else fail(SelfTestFailure::confirm);
    return state_;
  }

  //! The host's ota_confirm was written (the service takes it only after a pass).
  void confirmed_by_host() {
    if (state_ == SelfTestState::awaiting_confirm) state_ = SelfTestState::passed;
  }

  [[nodiscard]] SelfTestState state() const { return state_; }
  [[nodiscard]] SelfTestFailure failure() const { return failure_; }

 private:
  void fail(SelfTestFailure why) {
    state_ = SelfTestState::failed;
    failure_ = why;
  }

  SelfTestState state_;
  SelfTestFailure failure_ = SelfTestFailure::none;
  uint32_t periods_;
  uint32_t first_period_ = 0;
  bool started_ = false;
  bool host_confirms_ = false;
};

} // namespace rigfw
