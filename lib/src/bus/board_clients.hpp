#pragma once
// bus-send's clients of the wheel-legged robot's boards: one LinkClient per board asked, over the
// one port (the main board routes what is for a leg board), made when first asked; a wait that
// keeps the main board's watchdog fed; and --stats, every answered request's round trip per
// board, per hop (the main board's own; through a leg bus) and per leg bus (rig.bus-stats/1).
#include <chrono>
#include <cstdint>
#include <map>
#include <ostream>
#include <string>

#include "rig/bus/board_target.hpp"
#include "rig/bus/link_client.hpp"

namespace rig::bus {

class Boards {
 public:
  Boards(Transport& link, LinkOptions options) : link_(link), options_(options) {}
  //! The board's client, greeting it at its first request.
  LinkClient& operator[](const BoardTarget& t);
  //! The main board's client.
  LinkClient& main() { return (*this)[{"main", rigfw::main_board_address}]; }
  //! Waits `d`, keeping the main board's watchdog fed (a keep-alive every 100 ms).
  void wait(std::chrono::duration<double> d);
  //! Writes --stats' document.
  void write_stats(std::ostream& out) const;

 private:
  Transport& link_;
  LinkOptions options_;
  std::map<std::uint8_t, LinkClient> clients_;
  std::map<std::uint8_t, std::string> names_;
};

} // namespace rig::bus
