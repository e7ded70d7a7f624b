#pragma once
// The host side of an emulated board's run (sim-run --serve): SIGINT and SIGTERM end it at the
// next step, SIGPIPE (a host that hung up) is ignored; the port opened and announced on stderr;
// the host's bytes read with a timeout, the wall clock of the host's last byte kept for
// --idle-exit; the virtual clock's wall time for pacing.
#include <chrono>
#include <csignal>
#include <memory>
#include <ostream>
#include <string>

#include "rig/bus/served_port.hpp"
#include "rig/sim/serve.hpp"

namespace rig::sim {

class ServeSession {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::microseconds slice{100000}; // a wait is cut in slices to see a signal

  ServeSession(const ServeOptions& options, std::ostream& err);
  ~ServeSession();
  ServeSession(const ServeSession&) = delete;
  ServeSession& operator=(const ServeSession&) = delete;

  //! Opens the port at emulated time `t_s` and says where it is ("the emulated NAME is on PATH").
  void open(double t_s, const std::string& name);
  [[nodiscard]] bool is_open() const { return port_ != nullptr; }
  [[nodiscard]] bool paced() const { return o_.pace > 0; }
  //! The host's bytes appended to `in`, waiting at most `timeout` for the first.
  void receive(std::string& in, std::chrono::microseconds timeout);
  void send(const std::string& out) const { port_->write(out); }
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
};

} // namespace rig::sim
