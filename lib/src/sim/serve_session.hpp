#pragma once
// The host side of an emulated board's run (sim-run --serve): SIGINT and SIGTERM end it at the
// next step, SIGPIPE (a host that hung up) is ignored; the port opened and announced on stderr;
// the host's bytes read with a timeout, the wall clock of the host's last byte kept for
// --idle-exit; the virtual clock's wall time for pacing; the link's faults (--link-faults,
// link_faults.hpp) in both directions, on the emulated time of the last set_time.
#include <chrono>
#include <csignal>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "rig/bus/served_port.hpp"
#include "rig/sim/serve.hpp"
#include "link_faults.hpp"

namespace rig::sim {

class ServeSession {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::microseconds slice{100000}; // a wait is cut in slices to see a signal

  //! `unit_end`: what ends a frame or line on this board's link (its faults judge them whole).
  ServeSession(const ServeOptions& options, std::ostream& err, char unit_end);
  ~ServeSession();
  ServeSession(const ServeSession&) = delete;
  ServeSession& operator=(const ServeSession&) = delete;

  //! Opens the port at emulated time `t_s` and says where it is ("the emulated NAME is on PATH").
  void open(double t_s, const std::string& name);
  [[nodiscard]] bool is_open() const { return port_ != nullptr; }
  [[nodiscard]] bool paced() const { return o_.pace > 0; }
  //! The emulated time now, for the link's delays.
  void set_time(double t_s) { t_s_ = t_s; }
  //! The host's bytes appended to `in`, waiting at most `timeout` for the first.
  void receive(std::string& in, std::chrono::microseconds timeout);
  //! The board's bytes to the host (empty: only what the link's delay held is due now).
  void send(const std::string& out);
  //! The link holds bytes for their delay: an unpaced emulation must not wait for the host.
  [[nodiscard]] bool holding() const { return faults_ && faults_->holding(); }
  //! Paced: waits until the wall time of emulated time `t_s`, taking the host's bytes meanwhile;
  //! false when the run is to end.
  bool wait_until(double t_s, std::string& in);
  //! A signal came, or the host has been silent longer than --idle-exit.
  [[nodiscard]] bool should_end() const;
  [[nodiscard]] std::uint64_t dropped() const { return port_ ? port_->dropped() : 0; }
  //! Reports on stderr the bytes that found no host.
  void report_dropped() const;

 private:
  using Handler = void (*)(int);
  [[nodiscard]] Clock::duration wall(double t_s) const;

  const ServeOptions& o_;
  std::ostream& err_;
  Handler old_int_, old_term_, old_pipe_;
  std::unique_ptr<bus::ServedPort> port_;
  Clock::time_point t0_, last_heard_;
  std::optional<LinkFaults> faults_;
  double t_s_ = 0;
};

} // namespace rig::sim
