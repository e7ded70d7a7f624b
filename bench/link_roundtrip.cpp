// The round trip of a binary ping to the emulated wheel-legged robot's main board (sim-run
// wheel-leg --serve) over lib/bus: HELLO once, then N pings of 4 bytes, each to its pong, timed;
// prints "n p50 p99 max" in microseconds (bench/bus-roundtrip.sh). Usage: bench-link-roundtrip PORT N
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "rig/bus/link_client.hpp"
#include "rig/bus/port_name.hpp"
#include "rig/io/error.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: bench-link-roundtrip PORT N\n");
    return 2;
  }
  try {
    using Clock = std::chrono::steady_clock;
    const int n = std::atoi(argv[2]);
    auto link = rig::bus::open_port(argv[1], {}, rig::bus::Millis(1000));
    rig::bus::LinkClient main(*link, rigfw::main_board_address, {rig::bus::Millis(1000), 1}, rig::bus::fresh_session());
    main.greet();
    std::vector<double> us;
    const std::vector<std::uint8_t> stamp{1, 2, 3, 4};
    for (int i = 0; i < n + 100; ++i) {
      // the first 100 exchanges warm up and are not counted
      const auto t0 = Clock::now();
      const rig::bus::LinkReply r = main.call(rigfw::MessageId::ping, stamp, "ping");
      const auto t1 = Clock::now();
      if (r.payload != stamp) throw rig::Error(rig::Exit::failed, "the pong did not echo the ping");
      if (i >= 100) us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    std::sort(us.begin(), us.end());
    const auto at = [&](double q) { return us[static_cast<std::size_t>(q * static_cast<double>(us.size() - 1))]; };
    std::printf("%d %.1f %.1f %.1f\n", n, at(0.5), at(0.99), us.back());
    return 0;
  } catch (const rig::Error& e) {
    std::fprintf(stderr, "bench-link-roundtrip: %s\n", e.what());
    return static_cast<int>(e.code());
  }
}
