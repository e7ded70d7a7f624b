#pragma once
// The hip/wheel board application of the wheel-legged robot (paper sections 2.1, 2.4, 2.5: per
// leg, a rigid hip yaw joint, 70:1 motor and 4:1 belt, under PID position control with a smoothing
// of its reference, and the driven wheel, 43.8:1 motor, under PID speed control; Figure 21). Every
// control period it reads the hip's absolute encoder and the wheel's counter, checks them and the
// hip's range, and while RUNNING
//   hip:   r_s moves toward the main board's hip reference by at most rate_max T (the smoothing,
//          rigfw/ramp.hpp), then u_hip = PID(r_s - theta_hip) (rigfw/pid.hpp), volts
//   wheel: u_wheel = kf w_ref + PID(w_ref - w_wheel), volts, the wheel's speed w_wheel from the
//          counter's change over the period
// both limited to the driver's supply. The main board's mode (rigfw/leg_messages.hpp): run follows
// the references; hold keeps the hip at its smoothed reference and stops the wheel; low_power
// turns both motors off. A fault turns both motors off and is latched, with its code, until a
// reset. A watchdog (Config::reference_timeout_us) holds a RUNNING board (hip kept, wheel stopped)
// when the main board's references stop. A board of its own, not a mode of the joint board: its hardware (two drivers, a hip
// encoder and a wheel counter, no spring, no end switches) and its laws (two PIDs, no state
// space) share nothing with a non-rigid joint but the run states and the fault codes, which both
// take from firmware/core. Units: SI, radians; angular speeds at the wheel and at the hip.
#include <stdint.h>

#include "hip/hal/wheel_encoder.hpp"
#include "rigfw/absolute_angle.hpp"
#include "rigfw/board_state.hpp"
#include "rigfw/leg_fault.hpp"
#include "rigfw/leg_messages.hpp"
#include "rigfw/period_timer.hpp"
#include "rigfw/pid.hpp"
#include "rigfw/ramp.hpp"
#include "righal/absolute_encoder.hpp"
#include "righal/clock.hpp"
#include "righal/motor_driver.hpp"

namespace hip {

//! Read-only configuration. The paper gives none of these numbers: the defaults are estimates,
//! most from the SimTwo model of this robot (P33a/SimTwo RobotTh_wo_comm/LWR.xml), whose PIDs
//! are taken as the per-period sum and difference SimTwo's controllers apply, converted here to
//! gains per second at the 10 ms period.
template <class S>
struct Config {
  rigfw::BoardConfig board{0}; //!< no countdown: the main board sequences its legs
  uint32_t period_us = 10000;  //!< control period T (LWR.xml controller period 10 ms)
  S supply_V = S(12);          //!< the drivers' supply (paper: 12 V motors; LWR.xml vmax 12)
  //! Hip position PID on the smoothed reference, volts per rad (LWR.xml pidposition kp 4, kd 3
  //! per period: 0.03 V s/rad; the derivative's 5 ms filter is an estimate of ours).
  rigfw::PidConfig<S> hip_pid{S(4), S(0), S(0.03), S(0.005), S(-12), S(12), S(0)};
  S hip_rate_max_rad_s = S(3); //!< the smoothing's rate limit (share/rig/wheel-leg.json steer_rate_max_rad_s)
  S hip_limit_rad = S(3.4);    //!< |theta_hip| beyond this is a fault: the steering range pi and 0.26 rad over
  //! Wheel speed PID, volts per rad/s at the wheel (LWR.xml pidspeed kp 0.2, ki 0.04 per period: 4 V/rad).
  rigfw::PidConfig<S> wheel_pid{S(0.2), S(4), S(0), S(0), S(-12), S(12), S(0)};
  S wheel_feedforward_V_s = S(0.55); //!< volts per rad/s of wheel reference (LWR.xml pidspeed kf 0.55)
  S wheel_counts_per_turn = S(700.8); //!< counter edges per wheel turn (LWR.xml encoder ppr 700.8 = 16 x 43.8)
  rigfw::AbsoluteAngleConfig hip_encoder; //!< the hip's absolute encoder, on the hip axis
  //! RUNNING with no reference for longer than this: hold (the hip at its smoothed reference, the
  //! wheel stopped) until one arrives (0: no watchdog). A few of the main board's reference periods.
  uint32_t reference_timeout_us = 0;
};

//! The hal the app runs on.
template <class S>
struct Io {
  righal::Clock& clock;
  righal::MotorDriver<S>& hip_motor;
  righal::MotorDriver<S>& wheel_motor;
  righal::AbsoluteEncoder& hip_encoder;
  righal::WheelEncoder& wheel_encoder; //!< the wheel's quadrature counter
};

//! What the app measured and decided in its last control period (for logs and tests).
template <class S>
struct Telemetry {
  rigfw::BoardState state = rigfw::BoardState::idle;
  rigfw::LegFault fault = rigfw::LegFault::none; //!< the first fault since the last reset
  rigfw::LegMode mode = rigfw::LegMode::hold;    //!< the main board's last mode
  uint32_t periods = 0;
  uint32_t missed_periods = 0;
  S hip_ref_rad = S(0);          //!< the main board's hip reference
  S hip_smoothed_rad = S(0);     //!< the reference after the smoothing: what the PID tracks
  S hip_rad = S(0);
  S hip_rate_rad_s = S(0);       //!< backward difference over T
  S wheel_ref_rad_s = S(0);
  S wheel_rad_s = S(0);
  S hip_V = S(0);
  S wheel_V = S(0);
  bool reference_timed_out = false; //!< holding since the references stopped
  uint32_t reference_timeouts = 0;  //!< times the watchdog has fired
};

template <class S>
class App {
 public:
  explicit App(const Config<S>& config) : config_(config) {}

  //! The main board's reference and mode. The first run starts the board; hold keeps a started
  //! one powered but never starts one (a board that restarts while the robot is stopped, after an
  //! update, stays IDLE with its motors off).
  void set_reference(const rigfw::HipReference<S>& ref) {
    tel_.mode = ref.mode;
    tel_.hip_ref_rad = ref.hip_rad;
    tel_.wheel_ref_rad_s = ref.wheel_rad_s;
    if (ref.mode == rigfw::LegMode::run) start_wanted_ = true;
    reference_arrived_ = true;
    arrival_stamped_ = false;
  }
  //! The same, taken off the bus at clock reading `arrived_us`: the watchdog counts from then
  //! rather than from the next control period.
  void set_reference(const rigfw::HipReference<S>& ref, uint32_t arrived_us) {
    set_reference(ref);
    arrival_stamped_ = true;
    arrival_us_ = arrived_us;
  }

  //! A manual reset: clears the fault, back to IDLE with the motors off (a stop before it in the
  //! same period is undone by it, as they came in that order).
  void reset() {
    reset_wanted_ = true;
    stop_wanted_ = false;
  }

  //! The emergency stop: both motors off now, EMERGENCY from the next period, latched until a reset.
  void stop(Io<S>& io) {
    stop_wanted_ = true;
    reset_wanted_ = false; // a reset before it in the same period does not undo it
    motors_off(io);
  }

  //! New settings (the bus's parameters), taken only while the board does not run: false, and
  //! nothing changed, in READY or RUNNING.
  bool reconfigure(const Config<S>& config) {
    if (machine_.state == rigfw::BoardState::ready || machine_.state == rigfw::BoardState::running) return false;
    config_ = config;
    hip_angle_ = {};
    primed_ = false;
    return true;
  }

  [[nodiscard]] const Config<S>& config() const { return config_; }

  //! Call from the main loop, at least once a period; the period runs when due. True when it ran.
  bool tick(Io<S>& io) {
    if (!rigfw::period_due(timer_, io.clock.now_us(), config_.period_us, tel_.missed_periods)) return false;
    period(io);
    return true;
  }

  //! The state message for the main board (rigfw/leg_messages.hpp) of the hip board of `leg`.
  [[nodiscard]] rigfw::HipState<S> state_message(uint8_t leg) const {
    return {.from = {leg, rigfw::hip_board}, .state = tel_.state, .fault = tel_.fault, .hip_rad = tel_.hip_rad,
            .hip_rate_rad_s = tel_.hip_rate_rad_s, .wheel_rad_s = tel_.wheel_rad_s, .hip_motor_V = tel_.hip_V,
            .wheel_motor_V = tel_.wheel_V};
  }

  [[nodiscard]] const Telemetry<S>& telemetry() const { return tel_; }
  [[nodiscard]] rigfw::BoardState state() const { return machine_.state; }
  [[nodiscard]] rigfw::LegFault fault() const { return tel_.fault; }

 private:
  // one control period: sense, check, advance the machine, drive or stop the motors
  void period(Io<S>& io) {
    ++tel_.periods;
    const uint32_t now_ms = io.clock.now_ms();
    rigfw::BoardEvent event = rigfw::BoardEvent::none;
    if (reset_wanted_) {
      event = rigfw::BoardEvent::reset;
      tel_.fault = rigfw::LegFault::none;
      reset_wanted_ = start_wanted_ = stop_wanted_ = false;
    } else if (stop_wanted_) {
      event = rigfw::BoardEvent::stop;
      stop_wanted_ = start_wanted_ = false;
    } else if (start_wanted_) {
      event = rigfw::BoardEvent::start;
      start_wanted_ = false;
    }
    rigfw::LegFault f = sense(io);
    if (f == rigfw::LegFault::none && (tel_.hip_rad > config_.hip_limit_rad || -tel_.hip_rad > config_.hip_limit_rad))
      f = rigfw::LegFault::hip_out_of_range;
    if (f != rigfw::LegFault::none && tel_.fault == rigfw::LegFault::none) {
      tel_.fault = f;
      event = rigfw::BoardEvent::stop;
    }
    const rigfw::BoardState before = machine_.state;
    rigfw::board_step(config_.board, machine_, event, now_ms);
    // a start from countdown 0 passes READY on the same period
    if (machine_.state == rigfw::BoardState::ready) rigfw::board_step(config_.board, machine_, rigfw::BoardEvent::none, now_ms);
    tel_.state = machine_.state;
    watch_references(io.clock.now_us(), before);
    const bool run = machine_.state == rigfw::BoardState::running && tel_.mode != rigfw::LegMode::low_power;
    if (!run || before != rigfw::BoardState::running) enter_rest();
    if (run) control(io);
    else motors_off(io);
  }

  // the hip angle and rate; the wheel's speed from its counter
  rigfw::LegFault sense(Io<S>& io) {
    uint32_t counts = 0;
    if (!io.hip_encoder.read(counts)) return rigfw::LegFault::hip_encoder;
    const S hip = rigfw::absolute_angle_update<S>(config_.hip_encoder, hip_angle_, counts, io.hip_encoder.resolution());
    int32_t count = 0;
    if (!io.wheel_encoder.read(count)) return rigfw::LegFault::wheel_encoder;
    const S dt = period_s();
    tel_.hip_rate_rad_s = primed_ ? (hip - tel_.hip_rad) / dt : S(0);
    const int32_t edges = static_cast<int32_t>(static_cast<uint32_t>(count) - static_cast<uint32_t>(last_count_));
    tel_.wheel_rad_s = primed_ ? S(6.283185307179586476925) * S(edges) / (config_.wheel_counts_per_turn * dt) : S(0);
    tel_.hip_rad = hip;
    last_count_ = count;
    primed_ = true;
    return rigfw::LegFault::none;
  }

  // the watchdog, once a period while RUNNING: in the first period more than the timeout after the
  // last reference (its arrival when stamped, else the period that saw it; or entering RUNNING)
  // the mode becomes hold, until a reference arrives
  void watch_references(uint32_t now_us, rigfw::BoardState before) {
    if (machine_.state != rigfw::BoardState::running) return;
    if (reference_arrived_ || before != rigfw::BoardState::running) {
      last_reference_us_ = reference_arrived_ && arrival_stamped_ ? arrival_us_ : now_us;
      reference_arrived_ = false;
      tel_.reference_timed_out = false;
      return;
    }
    if (config_.reference_timeout_us == 0 || tel_.reference_timed_out || now_us - last_reference_us_ <= config_.reference_timeout_us) return;
    // low power has its motors off already: the hold would drive the hip again
    if (tel_.mode == rigfw::LegMode::low_power) return;
    tel_.reference_timed_out = true;
    ++tel_.reference_timeouts;
    tel_.mode = rigfw::LegMode::hold;
  }

  // while not driving, the smoothing starts from where the hip is and the loops start clean
  void enter_rest() {
    tel_.hip_smoothed_rad = tel_.hip_rad;
    rigfw::pid_reset(hip_state_);
    rigfw::pid_reset(wheel_state_);
  }

  // the two loops; hold keeps the smoothed hip reference and stops the wheel
  void control(Io<S>& io) {
    const S dt = period_s();
    const bool hold = tel_.mode == rigfw::LegMode::hold;
    if (!hold) tel_.hip_smoothed_rad = rigfw::ramp_toward(tel_.hip_smoothed_rad, tel_.hip_ref_rad, config_.hip_rate_max_rad_s * dt);
    tel_.hip_V = rigfw::pid_step(config_.hip_pid, hip_state_, tel_.hip_smoothed_rad, tel_.hip_rad, dt);
    const S w_ref = hold ? S(0) : tel_.wheel_ref_rad_s;
    const S u = config_.wheel_feedforward_V_s * w_ref + rigfw::pid_step(config_.wheel_pid, wheel_state_, w_ref, tel_.wheel_rad_s, dt);
    tel_.wheel_V = rigfw::clamp(u, -config_.supply_V, config_.supply_V);
    tel_.hip_V = rigfw::clamp(tel_.hip_V, -config_.supply_V, config_.supply_V);
    drive(io.hip_motor, tel_.hip_V);
    drive(io.wheel_motor, tel_.wheel_V);
  }

  // a voltage as direction and duty of the supply
  void drive(righal::MotorDriver<S>& motor, S volts) const {
    const S magnitude = volts < S(0) ? -volts : volts;
    const S duty = config_.supply_V > S(0) ? magnitude / config_.supply_V : S(0);
    motor.set(true, volts < S(0), duty > S(1) ? S(1) : duty);
  }

  void motors_off(Io<S>& io) {
    io.hip_motor.set(false, false, S(0));
    io.wheel_motor.set(false, false, S(0));
    tel_.hip_V = tel_.wheel_V = S(0);
  }

  S period_s() const { return S(config_.period_us > 0u ? config_.period_us : 1u) * S(1e-6); }

  Config<S> config_;
  rigfw::BoardMachine machine_;
  rigfw::PeriodTimer timer_;
  rigfw::AbsoluteAngleState hip_angle_;
  rigfw::PidState<S> hip_state_;
  rigfw::PidState<S> wheel_state_;
  int32_t last_count_ = 0;
  bool primed_ = false;
  bool start_wanted_ = false;
  bool reset_wanted_ = false;
  bool stop_wanted_ = false;
  bool reference_arrived_ = false;
  bool arrival_stamped_ = false; // reference_arrived_ at arrival_us_, not at the period that saw it
  uint32_t arrival_us_ = 0;
  uint32_t last_reference_us_ = 0;
  Telemetry<S> tel_;
};

} // namespace hip
