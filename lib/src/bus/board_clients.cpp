// bus-send's clients of the robot's boards, their waits and their round trips (board_clients.hpp).
#include "board_clients.hpp"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "rig/io/json_writer.hpp"

namespace rig::bus {

namespace {

using Clock = std::chrono::steady_clock;

// p50, p90, p99, max and a histogram of round trips (bins' upper edges in us, the last open)
io::OrderedJson summary(std::vector<double> rt, const LinkCounters& c) {
  io::OrderedJson j;
  j["count"] = rt.size();
  if (c.attempts > 0) j["attempts"] = c.attempts, j["restarts"] = c.restarts;
  if (rt.empty()) return j;
  std::sort(rt.begin(), rt.end());
  const auto at = [&](double q) { return rt[static_cast<std::size_t>(q * static_cast<double>(rt.size() - 1) + 0.5)]; };
  j["p50"] = at(0.5), j["p90"] = at(0.9), j["p99"] = at(0.99), j["max"] = rt.back();
  constexpr double edges[] = {50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000, 100000};
  auto& h = j["histogram"] = io::OrderedJson::array();
  std::size_t k = 0;
  for (double e : edges) {
    std::size_t n = 0;
    for (; k < rt.size() && rt[k] <= e; ++k) ++n;
    h.push_back({{"le", e}, {"count", n}});
  }
  h.push_back({{"le", "inf"}, {"count", rt.size() - k}});
  return j;
}

} // namespace

LinkClient& Boards::operator[](const BoardTarget& t) {
  auto it = clients_.find(t.address);
  if (it == clients_.end()) {
    it = clients_.try_emplace(t.address, link_, t.address, options_, fresh_session()).first;
    names_[t.address] = t.name;
  }
  return it->second;
}

void Boards::wait(std::chrono::duration<double> d) {
  LinkClient& m = main();
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(d);
  for (auto now = Clock::now(); now < until; now = Clock::now()) {
    m.listen(std::min<Millis>(Millis(100), std::chrono::duration_cast<Millis>(until - now) + Millis(1)));
    m.send(rigfw::MessageId::keep_alive, {});
  }
}

void Boards::write_stats(std::ostream& out) const {
  io::OrderedJson doc;
  doc["schema"] = "rig.bus-stats/1";
  doc["unit"] = "us";
  std::map<std::string, std::vector<double>> hop, bus;
  auto& boards = doc["boards"] = io::OrderedJson::object();
  for (const auto& [address, c] : clients_) {
    const std::vector<double>& rt = c.counters().round_trip_us;
    boards[names_.at(address)] = summary(rt, c.counters());
    const bool own = address == rigfw::main_board_address;
    auto& h = hop[own ? "host-main" : "host-main-leg"];
    h.insert(h.end(), rt.begin(), rt.end());
    if (!own) {
      auto& b = bus[fmt::format("leg{}", rigfw::bus_of(address) - rigfw::leg_bus_first)];
      b.insert(b.end(), rt.begin(), rt.end());
    }
  }
  auto& hops = doc["hops"] = io::OrderedJson::object();
  for (const auto& [name, rt] : hop) hops[name] = summary(rt, {});
  auto& buses = doc["buses"] = io::OrderedJson::object();
  for (const auto& [name, rt] : bus) buses[name] = summary(rt, {});
  io::write_json(out, doc, io::JsonLayout::expanded);
}

} // namespace rig::bus
