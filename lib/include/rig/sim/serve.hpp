#pragma once
// What every emulated board of sim-run --serve shares: how it serves (the port, the pacing of its
// virtual clock, when it ends) and the parsing of --pace.
#include <string>

namespace rig::sim {

//! How an emulation serves.
struct ServeOptions {
  std::string port;  //!< a path for the pty's link, "pty" for none, or tcp:HOST:PORT
  double pace = 1;   //!< emulated seconds per wall second; 0: unpaced
  double idle_exit_s = 0; //!< end after this many wall-clock seconds without a byte from the host; 0: never
  double max_time_s = 0;  //!< end at this emulated time; 0: never (wheel-leg; Airsat's job has its own)
  std::string link_faults; //!< --link-faults drop=P,flip=P,delay=S[,seed=N]; empty: none
  std::string self_test_fails; //!< --self-test-fails X.Y.Z[,X.Y.Z...]: the leg boards' versions whose self-test fails (wheel-leg)
};

//! Parses --pace: "real" (1), "none" (0) or a positive factor; a usage error otherwise.
double parse_pace(const std::string& text);

} // namespace rig::sim
