// The emulated Airsat board's link to its host: the port made at the run's first tick, the
// virtual clock paced (or not) at each tick, the board's lines out after it; signals end it.
#include "rig/sim/airsat_serve.hpp"

#include "serve_session.hpp"

namespace rig::sim {

namespace {

class ServeLink final : public BoardLink {
 public:
  explicit ServeLink(ServeSession& session) : session_(session) {}

  bool before_tick(double t, bool board_waits, std::string& in) override {
    if (!session_.is_open()) session_.open(t, "Airsat board");
    session_.set_time(t);
    // paced: the tick at t runs at t0 + t / pace; what the host sends meanwhile goes in
    if (session_.paced()) return session_.wait_until(t, in);
    // unpaced: what has arrived; a board that only a line can change waits for one
    session_.receive(in, std::chrono::microseconds(0));
    while (board_waits && in.empty() && !session_.holding()) {
      if (session_.should_end()) return false;
      session_.receive(in, ServeSession::slice);
    }
    return !session_.should_end();
  }

  void after_tick(const std::string& out) override { session_.send(out); }

 private:
  ServeSession& session_;
};

} // namespace

int run_served_airsat(const AirsatRunOptions& job, const AirsatServeOptions& serve, const io::Streams& streams) {
  ServeSession session(serve, streams.err, '\n');
  ServeLink link(session);
  const int status = sim_run_airsat(job, streams, &link);
  session.report_dropped();
  return status;
}

} // namespace rig::sim
