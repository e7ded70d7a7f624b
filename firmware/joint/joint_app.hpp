#pragma once
// The joint board application of the wheel-legged robot (paper sections 2.2-2.4): one
// non-rigid joint, a motor coupled to its link through a spring, with an AS5048 absolute encoder on
// each side. Every control period T it reads both angles, checks the spring and the end switches,
// and while RUNNING applies the discrete LQI of joint_control.hpp, its voltage limited to the
// driver's supply. A fault turns the motor off and is latched, with its code, until a reset.
// A watchdog (Config::reference_timeout_us) puts a RUNNING joint into its safe hold when the main
// board's references stop: the link held where it is, as on entering RUNNING, until one arrives.
// The same code runs on the Nano 33 IoT and on the host.
#include <stdint.h>

#include "joint/hal/end_switches.hpp"
#include "joint/joint_control.hpp"
#include "rigfw/absolute_angle.hpp"
#include "rigfw/board_state.hpp"
#include "rigfw/command_line.hpp"
#include "rigfw/leg_fault.hpp"
#include "rigfw/leg_messages.hpp"
#include "rigfw/period_timer.hpp"
#include "rigfw/serial_text.hpp"
#include "righal/absolute_encoder.hpp"
#include "righal/clock.hpp"
#include "righal/motor_driver.hpp"
#include "righal/serial.hpp"

namespace joint {

//! Why the board turned its motor off; latched until a reset. The codes, shared with the other
//! boards of a leg, cross the wire in the leg's state message (rigfw/leg_fault.hpp).
using Fault = rigfw::LegFault;
using rigfw::fault_name;

//! Read-only configuration (on the board: from flash, section 2.2).
template <class S>
struct Config {
  rigfw::BoardConfig board{0}; //!< no countdown: the main board sequences its joints
  Gains<S> gains;              //!< designed at period_us
  uint32_t period_us = 5000;   //!< control period T (> 0; joint1-lqi and joint2-lqi are designed at 200 Hz)
  S supply_V = S(12);          //!< the driver's supply (12 V motors, DRV8871): |u| is limited to it
  //! |theta_m - theta_j| beyond which the spring would be damaged. The paper gives no figure; set it
  //! from the spring's travel.
  S spring_extension_max_rad = S(0.35);
  //! RUNNING with no reference for longer than this: the safe hold (0: no watchdog). Set it to a
  //! few of the main board's reference periods.
  uint32_t reference_timeout_us = 0;
  rigfw::AbsoluteAngleConfig link_encoder;  //!< theta_j
  rigfw::AbsoluteAngleConfig motor_encoder; //!< theta_m ("Absolute Encoder In", on the motor side)
};

//! The hal the app runs on.
template <class S>
struct Io {
  righal::Clock& clock;
  righal::Serial& serial;
  righal::MotorDriver<S>& motor;
  righal::AbsoluteEncoder& link_encoder;
  righal::AbsoluteEncoder& motor_encoder;
  righal::EndSwitches& end_switches;
};

//! What the app measured and decided in its last control period (for logs and tests).
template <class S>
struct Telemetry {
  rigfw::BoardState state = rigfw::BoardState::idle;
  Fault fault = Fault::none;   //!< the first fault since the last reset
  uint32_t periods = 0;        //!< control periods run
  uint32_t missed_periods = 0; //!< periods skipped because tick() came more than a period late
  uint32_t serial_dropped = 0; //!< message bytes the serial line did not take
  S theta_ref_rad = S(0);
  S omega_ref_rad_s = S(0);
  S theta_j_rad = S(0);        //!< link angle
  S omega_j_rad_s = S(0);      //!< link rate, backward difference over T
  S theta_m_rad = S(0);        //!< motor-side angle
  S spring_extension_rad = S(0); //!< theta_m - theta_j
  S u_V = S(0);                //!< voltage commanded (0 with the motor off)
  S integral_rad_s = S(0);     //!< the LQI's integrator z, the integrated theta_ref - theta_j
  bool limited = false;        //!< u_V is at the supply
  bool reference_timed_out = false; //!< in the safe hold since the references stopped
  uint32_t reference_timeouts = 0;  //!< times the watchdog has fired
};

template <class S>
class App {
 public:
  explicit App(const Config<S>& config)
      : config_(config), law_(controller(config.gains, S(config.period_us) * S(1e-6), config.supply_V)) {}

  //! The main board's reference. Entering RUNNING, or the watchdog, holds the link where it is
  //! until one arrives.
  void set_reference(S theta_rad, S omega_rad_s) {
    hold_at(theta_rad, omega_rad_s);
    reference_arrived_ = true;
    arrival_stamped_ = false;
  }
  //! The main board is alive but sends no new target (a hold): the watchdog counts from
  //! `arrived_us`, the target stays where it is.
  void note_reference(uint32_t arrived_us) {
    reference_arrived_ = true;
    arrival_stamped_ = true;
    arrival_us_ = arrived_us;
  }

  //! The same, taken off the bus at clock reading `arrived_us`: the watchdog counts from then
  //! rather than from the next control period.
  void set_reference(S theta_rad, S omega_rad_s, uint32_t arrived_us) {
    set_reference(theta_rad, omega_rad_s);
    arrival_stamped_ = true;
    arrival_us_ = arrived_us;
  }

  //! A command from the bus (start, stop, reset), as the same line on the serial console.
  void command(Io<S>& io, rigfw::BoardEvent event) { apply(io, event, io.clock.now_ms()); }

  //! New settings (the bus's parameters), taken only while the joint does not run: false, and
  //! nothing changed, in READY or RUNNING.
  bool reconfigure(const Config<S>& config) {
    if (machine_.state == rigfw::BoardState::ready || machine_.state == rigfw::BoardState::running) return false;
    config_ = config;
    law_ = controller(config.gains, period_s(), config.supply_V);
    // the angles are read anew from the (maybe new) encoder zeros
    link_angle_ = {};
    motor_angle_ = {};
    have_rate_ = false;
    return true;
  }

  [[nodiscard]] const Config<S>& config() const { return config_; }

  //! Call from the main loop, at least once a period: serial commands are taken on every call, the
  //! control period runs when due (every period_us on the clock, without drift). True when it ran.
  bool tick(Io<S>& io) {
    const uint32_t now_ms = io.clock.now_ms();
    for (int c = io.serial.read(); c >= 0; c = io.serial.read())
      if (line_.push(static_cast<char>(c))) apply(io, rigfw::parse_command(line_.line()), now_ms);
    // a call k periods late skips k periods
    if (!rigfw::period_due(timer_, io.clock.now_us(), config_.period_us, tel_.missed_periods)) return false;
    period(io, now_ms);
    return true;
  }

  //! The state message for the main board (rigfw/leg_messages.hpp) of joint `joint` (1, 2) of `leg`.
  [[nodiscard]] rigfw::JointState<S> state_message(uint8_t leg, uint8_t joint) const {
    return {.from = {leg, joint}, .state = tel_.state, .fault = tel_.fault, .theta_link_rad = tel_.theta_j_rad,
            .theta_motor_rad = tel_.theta_m_rad, .spring_extension_rad = tel_.spring_extension_rad,
            .omega_link_rad_s = tel_.omega_j_rad_s, .motor_V = tel_.u_V};
  }

  [[nodiscard]] const Telemetry<S>& telemetry() const { return tel_; }
  [[nodiscard]] rigfw::BoardState state() const { return machine_.state; }
  [[nodiscard]] Fault fault() const { return tel_.fault; }

 private:
  // one control period: sense, check, advance the machine, drive or stop the motor
  void period(Io<S>& io, uint32_t now_ms) {
    ++tel_.periods;
    Fault f = sense(io);
    if (f == Fault::none) f = check(io);
    if (f != Fault::none && tel_.fault == Fault::none) {
      tel_.fault = f;
      tel_.serial_dropped += static_cast<uint32_t>(rigfw::write_message(io.serial, "fault", fault_name(f)));
      apply(io, rigfw::BoardEvent::stop, now_ms);
    }
    apply(io, rigfw::BoardEvent::none, now_ms);
    tel_.state = machine_.state;
    if (machine_.state == rigfw::BoardState::running) watch_references(io);
    if (machine_.state == rigfw::BoardState::running) control(io);
    else motor_off(io);
  }

  // both angles; the link rate by a backward difference over the period
  Fault sense(Io<S>& io) {
    uint32_t counts = 0;
    if (!io.link_encoder.read(counts)) return Fault::link_encoder;
    const S theta_j = rigfw::absolute_angle_update<S>(config_.link_encoder, link_angle_, counts, io.link_encoder.resolution());
    if (!io.motor_encoder.read(counts)) return Fault::motor_encoder;
    tel_.theta_m_rad = rigfw::absolute_angle_update<S>(config_.motor_encoder, motor_angle_, counts, io.motor_encoder.resolution());
    tel_.omega_j_rad_s = have_rate_ ? (theta_j - tel_.theta_j_rad) / period_s() : S(0);
    have_rate_ = true;
    tel_.theta_j_rad = theta_j;
    tel_.spring_extension_rad = tel_.theta_m_rad - tel_.theta_j_rad;
    return Fault::none;
  }

  // the spring's extension (section 2.2) and the end switches
  Fault check(Io<S>& io) {
    const S e = tel_.spring_extension_rad;
    if (e > config_.spring_extension_max_rad || -e > config_.spring_extension_max_rad) return Fault::spring_overextended;
    const righal::EndSwitchReading sw = io.end_switches.read();
    if (sw.low) return Fault::end_switch_low;
    if (sw.high) return Fault::end_switch_high;
    return Fault::none;
  }

  // the law of joint_control.hpp; the voltage as direction and duty of the supply
  void control(Io<S>& io) {
    const S v[input_count] = {tel_.theta_ref_rad, tel_.omega_ref_rad_s, tel_.theta_j_rad, tel_.omega_j_rad_s, tel_.theta_m_rad};
    S u[1];
    rigfw::state_space_step(law_, law_state_, v, u);
    tel_.u_V = u[0];
    tel_.integral_rad_s = law_state_.x[0];
    tel_.limited = law_state_.limited;
    const S magnitude = u[0] < S(0) ? -u[0] : u[0];
    const S duty = config_.supply_V > S(0) ? magnitude / config_.supply_V : S(0);
    io.motor.set(true, u[0] < S(0), duty > S(1) ? S(1) : duty);
  }

  // the watchdog, once a period while RUNNING: it fires in the first period more than the timeout
  // after the last reference (so within the timeout plus one period of its arrival when stamped,
  // of the period that saw it otherwise)
  void watch_references(Io<S>& io) {
    const uint32_t now_us = io.clock.now_us();
    if (reference_arrived_) {
      reference_arrived_ = false;
      last_reference_us_ = arrival_stamped_ ? arrival_us_ : now_us;
      tel_.reference_timed_out = false;
      return;
    }
    if (config_.reference_timeout_us == 0 || tel_.reference_timed_out) return;
    if (now_us - last_reference_us_ <= config_.reference_timeout_us) return;
    tel_.reference_timed_out = true;
    ++tel_.reference_timeouts;
    hold_at(tel_.theta_j_rad, S(0));
    tel_.serial_dropped += static_cast<uint32_t>(rigfw::write_message(io.serial, "watchdog", "reference"));
  }

  void hold_at(S theta_rad, S omega_rad_s) {
    tel_.theta_ref_rad = theta_rad;
    tel_.omega_ref_rad_s = omega_rad_s;
  }

  void motor_off(Io<S>& io) {
    io.motor.set(false, false, S(0));
    tel_.u_V = S(0);
    tel_.limited = false;
  }

  // a state change: a reset clears the fault, RUNNING starts from rest at the present angle
  void apply(Io<S>& io, rigfw::BoardEvent event, uint32_t now_ms) {
    const rigfw::BoardState before = machine_.state;
    if (event == rigfw::BoardEvent::reset) tel_.fault = Fault::none;
    const rigfw::BoardState after = rigfw::board_step(config_.board, machine_, event, now_ms);
    if (after == before) return;
    if (after == rigfw::BoardState::running) {
      rigfw::state_space_reset(law_state_);
      tel_.integral_rad_s = law_state_.x[0];
      hold_at(tel_.theta_j_rad, S(0));
      reference_arrived_ = true; // the watchdog counts from here
      arrival_stamped_ = false;
      tel_.reference_timed_out = false;
    } else {
      motor_off(io);
    }
    tel_.serial_dropped += static_cast<uint32_t>(rigfw::write_message(io.serial, "state", rigfw::state_name(after)));
  }

  S period_s() const { return S(config_.period_us) * S(1e-6); }

  Config<S> config_;
  Controller<S> law_;
  rigfw::StateSpaceState<S, 1> law_state_;
  rigfw::BoardMachine machine_;
  rigfw::LineBuffer<32> line_;
  rigfw::AbsoluteAngleState link_angle_;
  rigfw::AbsoluteAngleState motor_angle_;
  bool have_rate_ = false;
  bool reference_arrived_ = false;
  bool arrival_stamped_ = false; // reference_arrived_ at arrival_us_, not at the period that saw it
  uint32_t arrival_us_ = 0;
  uint32_t last_reference_us_ = 0;
  rigfw::PeriodTimer timer_;
  Telemetry<S> tel_;
};

} // namespace joint
