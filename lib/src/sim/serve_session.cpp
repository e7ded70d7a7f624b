// The host side of an emulated board's run (serve_session.hpp).
#include "serve_session.hpp"

#include <cstdlib>

#include <fmt/format.h>

#include "rig/io/error.hpp"

namespace rig::sim {

namespace {
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop_signal(int sig) { stop_signal = sig; }
} // namespace

double parse_pace(const std::string& text) {
  if (text == "real") return 1;
  if (text == "none") return 0;
  char* end = nullptr;
  const double p = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(p > 0) || p > 1e9)
    fail_usage(fmt::format("--pace: '{}' is not real, none or a positive factor", text));
  return p;
}

ServeSession::ServeSession(const ServeOptions& options, std::ostream& err, char unit_end)
    : o_(options), err_(err), old_int_(std::signal(SIGINT, on_stop_signal)), old_term_(std::signal(SIGTERM, on_stop_signal)),
      old_pipe_(std::signal(SIGPIPE, SIG_IGN)) {
  stop_signal = 0;
  if (!options.link_faults.empty()) {
    LinkFaultSpec spec = parse_link_faults(options.link_faults);
    spec.unit_end = unit_end;
    if (spec.any()) faults_.emplace(spec);
  }
}

ServeSession::~ServeSession() {
  std::signal(SIGINT, old_int_);
  std::signal(SIGTERM, old_term_);
  std::signal(SIGPIPE, old_pipe_);
}

void ServeSession::open(double t_s, const std::string& name) {
  port_ = bus::serve_port(o_.port);
  const bool linked = o_.port != "pty" && o_.port.rfind("tcp:", 0) != 0;
  err_ << fmt::format("sim-run: the emulated {} is on {}{}\n", name, port_->where(), linked ? fmt::format(" (linked as {})", o_.port) : "");
  err_.flush();
  t0_ = Clock::now() - wall(t_s);
  last_heard_ = Clock::now();
}

ServeSession::Clock::duration ServeSession::wall(double t_s) const {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.pace > 0 ? t_s / o_.pace : 0.0));
}

void ServeSession::receive(std::string& in, std::chrono::microseconds timeout) {
  char buf[512];
  const std::size_t n = port_->read_some(buf, timeout);
  if (n > 0) last_heard_ = Clock::now();
  if (faults_) in += faults_->pass(LinkFaults::to_board, std::string_view(buf, n), t_s_);
  else in.append(buf, n);
}

void ServeSession::send(const std::string& out) {
  if (faults_) port_->write(faults_->pass(LinkFaults::to_host, out, t_s_));
  else if (!out.empty()) port_->write(out);
}

bool ServeSession::wait_until(double t_s, std::string& in) {
  using std::chrono::microseconds;
  const auto due = t0_ + wall(t_s);
  for (auto now = Clock::now(); now < due; now = Clock::now()) {
    if (should_end()) return false;
    receive(in, std::min<microseconds>(std::chrono::duration_cast<microseconds>(due - now) + microseconds(1), slice));
  }
  return !should_end();
}

bool ServeSession::should_end() const {
  if (stop_signal != 0) return true;
  return o_.idle_exit_s > 0 && Clock::now() - last_heard_ > std::chrono::duration<double>(o_.idle_exit_s);
}

void ServeSession::report_dropped() const {
  if (dropped() > 0) err_ << fmt::format("sim-run: {} bytes the board wrote found no host and were dropped\n", dropped());
  if (faults_)
    err_ << fmt::format("sim-run: the link's faults: {} frames or lines lost, {} with a bit flipped\n", faults_->dropped(), faults_->flipped());
}

} // namespace rig::sim
