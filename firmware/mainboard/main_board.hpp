#pragma once
// The main board as a whole (paper section 2.3: the Teensy 4.1 between the host's USB link and the
// four leg buses), what its main loop runs:
//   - the host's line: each good frame for the main board goes to its answering end
//     (rigfw/link_endpoint.hpp, mainboard/host_link.hpp), each frame for a leg board is routed to
//     that leg's bus (mainboard/leg_bus_master.hpp relays it and hands its answer back), a
//     broadcast is taken here and relayed to every bus; an emergency stop to the main board or to
//     every board goes to every bus at once, ahead of the schedule, one to every board of a bus
//     to that bus; one to a single board is routed as any request;
//   - the host watchdog: once the host has a session, a host silent for host_timeout_us stops the
//     robot (mainboard_app.hpp's stop: the wheels stop, the hips hold) until its next command;
//   - the app's tick every period: the timed stream's row for it (mainboard/timed_stream.hpp),
//     the legs' last states in, the references out to the buses, and the telemetry record when
//     the host asked for one (mainboard/telemetry_record.hpp);
//   - the four buses' schedules.
// Units: the clock in microseconds (wrap-safe differences).
#include <stddef.h>
#include <stdint.h>

#include "mainboard/host_link.hpp"
#include "mainboard/leg_bus_master.hpp"
#include "mainboard/mainboard_app.hpp"
#include "rigfw/bus_address.hpp"
#include "rigfw/frame_decoder.hpp"
#include "rigfw/link_endpoint.hpp"
#include "righal/serial.hpp"

namespace mainboard {

struct MainBoardConfig {
  LegBusConfig bus;
  uint32_t host_timeout_us = 300000; //!< the host watchdog (bus-send's keep-alives come every 100 ms)
};

//! What the main board has counted on its host line.
struct HostLineCounts {
  uint32_t frames = 0;        //!< good frames from the host
  uint32_t bad_frames = 0;    //!< frames the decoder refused
  uint32_t routed = 0;        //!< frames handed to a leg bus
  uint32_t route_refused = 0; //!< frames for a bus that had one waiting (the host retries)
  uint32_t not_routable = 0;  //!< frames for an address on no bus
  uint32_t watchdog_stops = 0; //!< times the host watchdog stopped the robot
};

template <class S>
class MainBoard {
 public:
  MainBoard(const Config<S>& app_config, const MainBoardConfig& config, uint16_t session, rigfw::OtaVersion firmware)
      : config_(config), app_(app_config), handler_(app_, stream_, telemetry_, firmware), endpoint_(rigfw::main_board_address, session),
        buses_{{0, config.bus, session}, {1, config.bus, session}, {2, config.bus, session}, {3, config.bus, session}} {}

  //! The main board's HELLO to the host, once at start (the USB link is a line of its own).
  void start(righal::Serial& host) {
    uint8_t wire[rigfw::max_wire_bytes];
    send(host, wire, endpoint_.hello(rigfw::host_address, wire));
  }

  //! The main loop's work at clock reading `now_us`: the host's line, the watchdog, the app's tick
  //! when due, the leg buses.
  void poll(uint32_t now_us, righal::Serial& host, righal::Serial* const (&legs)[wheel_leg_count]) {
    read_host(now_us, host);
    watch_host(now_us);
    if (!ticked_ || static_cast<uint32_t>(now_us - last_tick_us_) >= period_us()) tick(now_us, host);
    uint8_t wire[rigfw::max_wire_bytes];
    for (uint8_t l = 0; l < wheel_leg_count; ++l) {
      buses_[l].poll(now_us, *legs[l]);
      send(host, wire, buses_[l].take_routed_answer(wire));
    }
  }

  [[nodiscard]] App<S>& app() { return app_; }
  [[nodiscard]] const LegBusMaster<S>& bus(uint8_t leg) const { return buses_[leg]; }
  [[nodiscard]] const HostLineCounts& counts() const { return counts_; }
  [[nodiscard]] const rigfw::LinkEndpoint& endpoint() const { return endpoint_; }
  [[nodiscard]] const TimedStream<S>& stream() const { return stream_; }
  //! When the app ticks next.
  [[nodiscard]] uint32_t next_tick_us() const { return last_tick_us_ + period_us(); }

 private:
  [[nodiscard]] uint32_t period_us() const { return static_cast<uint32_t>(app_.config().period_s * S(1e6) + S(0.5)); }

  void tick(uint32_t now_us, righal::Serial& host) {
    ticked_ = true;
    last_tick_us_ = now_us;
    if (stream_.active()) drive_stream(now_us);
    rigfw::LegState<S> states[wheel_leg_count];
    for (uint8_t l = 0; l < wheel_leg_count; ++l) states[l] = buses_[l].states();
    rigfw::LegReference<S> refs[wheel_leg_count];
    app_.tick(states, nullptr, refs);
    for (uint8_t l = 0; l < wheel_leg_count; ++l) buses_[l].set_references(refs[l]);
    if (telemetry_.due(now_us)) send_telemetry(now_us, states, host);
  }

  // the stream's values at this tick: a twist, or each leg's steer, wheel and posture
  void drive_stream(uint32_t now_us) {
    typename TimedStream<S>::Values v;
    if (!stream_.at_tick(now_us, v)) {
      app_.stop();
      return;
    }
    if (stream_.kind() == StreamKind::twist) {
      app_.start_twist({v[0], v[1], v[2]});
      return;
    }
    S steer[wheel_leg_count], rim[wheel_leg_count];
    for (uint8_t l = 0; l < wheel_leg_count; ++l) {
      const S* leg = v + joint_values_per_leg * l;
      steer[l] = leg[0], rim[l] = leg[1];
      // a joint whose theta is NaN keeps its posture
      for (uint8_t j = 0; j < 2; ++j)
        if (leg[2 + j] == leg[2 + j]) (void)app_.set_joint_position(l, static_cast<uint8_t>(j + 1), leg[2 + j]);
    }
    app_.drive_joints(steer, rim);
  }

  // the tick's record to the host (mainboard/telemetry_record.hpp), unasked, in the main board's session
  void send_telemetry(uint32_t now_us, const rigfw::LegState<S> (&states)[wheel_leg_count], righal::Serial& host) {
    const Telemetry<S>& t = app_.telemetry();
    TelemetryRecord r;
    r.board_us = now_us;
    r.pose[0] = float(t.pose.x_m), r.pose[1] = float(t.pose.y_m), r.pose[2] = float(t.pose.theta_rad);
    r.twist[0] = float(t.twist_measured.v), r.twist[1] = float(t.twist_measured.vn), r.twist[2] = float(t.twist_measured.omega);
    r.twist_ref[0] = float(t.twist_ref.v), r.twist_ref[1] = float(t.twist_ref.vn), r.twist_ref[2] = float(t.twist_ref.omega);
    r.drive = static_cast<uint8_t>(t.drive);
    r.fault_stop = t.stopped_by_fault ? 1 : 0;
    for (uint8_t l = 0; l < wheel_leg_count; ++l) {
      const rigfw::LegState<S>& s = states[l];
      TelemetryRecord::Leg& o = r.leg[l];
      o.steer = float(s.hip.hip_rad);
      o.wheel = float(s.hip.wheel_rad_s * app_.config().wheel_radius_m);
      o.theta1 = float(s.joint[0].theta_link_rad);
      o.theta2 = float(s.joint[1].theta_link_rad);
      o.state[0] = static_cast<uint8_t>(s.hip.state);
      o.state[1] = static_cast<uint8_t>(s.joint[0].state);
      o.state[2] = static_cast<uint8_t>(s.joint[1].state);
      for (uint8_t b = 0; b < 3; ++b) o.at_us[b] = buses_[l].state_time_us(b);
    }
    uint8_t payload[telemetry_record_bytes];
    (void)put_telemetry(payload, r);
    const rigfw::FrameHeader h{rigfw::wire_version, rigfw::flag_unasked, endpoint_.session(), telemetry_.seq, rigfw::host_address, rigfw::main_board_address,
                               static_cast<uint8_t>(rigfw::MessageId::telemetry), static_cast<uint8_t>(telemetry_record_bytes)};
    uint8_t wire[rigfw::max_wire_bytes];
    send(host, wire, rigfw::encode_frame(h, payload, wire));
  }

  void read_host(uint32_t now_us, righal::Serial& host) {
    for (int c = host.read(); c >= 0; c = host.read()) {
      const rigfw::FrameStatus s = decoder_.push(static_cast<uint8_t>(c));
      if (s == rigfw::FrameDecoder::pending) continue;
      if (s != rigfw::FrameStatus::ok) {
        ++counts_.bad_frames;
        continue;
      }
      ++counts_.frames;
      from_host(decoder_.header(), decoder_.payload(), now_us, host);
    }
  }

  void from_host(const rigfw::FrameHeader& h, const uint8_t* payload, uint32_t now_us, righal::Serial& host) {
    if (h.src == rigfw::host_address) {
      last_host_us_ = now_us;
      host_silent_ = false;
    }
    const uint8_t bus = rigfw::bus_of(h.dst);
    const bool own = bus == 0, everywhere = bus == rigfw::every;
    const bool stop = h.msg_id == static_cast<uint8_t>(rigfw::MessageId::emergency_stop);
    // the main board's own, and every broadcast
    if (own || everywhere) {
      handler_.set_clock(now_us, ticked_ ? next_tick_us() : now_us);
      uint8_t wire[rigfw::max_wire_bytes];
      send(host, wire, endpoint_.receive(h, payload, handler_, wire).reply_bytes);
    }
    for (uint8_t l = 0; l < wheel_leg_count; ++l) {
      const bool this_bus = everywhere || bus == rigfw::leg_bus_first + l;
      // a stop for the robot, or for all of a bus's boards, goes ahead of the schedule
      if (stop && (own || (this_bus && rigfw::node_of(h.dst) == rigfw::every))) {
        buses_[l].emergency_stop();
        continue;
      }
      if (own || !this_bus) continue;
      if (buses_[l].route(h, payload)) ++counts_.routed;
      else ++counts_.route_refused;
    }
    if (!own && !everywhere && (bus < rigfw::leg_bus_first || bus >= rigfw::leg_bus_first + wheel_leg_count)) ++counts_.not_routable;
  }

  void watch_host(uint32_t now_us) {
    if (host_silent_ || !endpoint_.has_session_with(rigfw::host_address)) return;
    if (static_cast<uint32_t>(now_us - last_host_us_) <= config_.host_timeout_us) return;
    host_silent_ = true;
    ++counts_.watchdog_stops;
    stream_.cancel();
    app_.stop();
  }

  static void send(righal::Serial& line, const uint8_t* wire, size_t n) {
    if (n > 0) (void)line.write(reinterpret_cast<const char*>(wire), n);
  }

  MainBoardConfig config_;
  App<S> app_;
  TimedStream<S> stream_;
  TelemetrySchedule telemetry_;
  HostLink<S> handler_;
  rigfw::LinkEndpoint endpoint_;
  rigfw::FrameDecoder decoder_;
  LegBusMaster<S> buses_[wheel_leg_count];
  HostLineCounts counts_;
  uint32_t last_host_us_ = 0;
  uint32_t last_tick_us_ = 0;
  bool ticked_ = false;
  bool host_silent_ = false;
};

} // namespace mainboard
