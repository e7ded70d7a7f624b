// Seeded faults on an emulated board's host link (link_faults.hpp).
#include "link_faults.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "rig/io/error.hpp"

namespace rig::sim {

LinkFaultSpec parse_link_faults(const std::string& text) {
  LinkFaultSpec s;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t comma = text.find(',', at);
    const std::string item = text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    at = comma == std::string::npos ? text.size() : comma + 1;
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    const bool number = !value.empty() && end == value.c_str() + value.size();
    if (key == "drop" && number && v >= 0 && v <= 1) s.drop = v;
    else if (key == "flip" && number && v >= 0 && v <= 1) s.flip = v;
    else if (key == "delay" && number && v >= 0 && v <= 10) s.delay_s = v;
    else if (key == "seed" && number && v >= 0 && v < 1.8e19 && v == std::floor(v)) s.seed = static_cast<std::uint64_t>(v);
    else if (key == "way" && (value == "both" || value == "in" || value == "out")) s.to_board = value != "out", s.to_host = value != "in";
    else
      fail_usage(fmt::format("--link-faults: '{}': expected drop=P or flip=P (P from 0 to 1), delay=S (0 to 10 s), seed=N or "
                             "way=both|in|out, separated by commas",
                             item));
  }
  return s;
}

std::string LinkFaults::pass(Direction d, std::string_view bytes, double t_s) {
  if (!(d == to_board ? spec_.to_board : spec_.to_host)) return std::string(bytes);
  Way& w = way_[d];
  std::uniform_real_distribution<double> p(0, 1);
  for (char c : bytes) {
    w.partial.push_back(c);
    if (c != spec_.unit_end) continue;
    std::string unit;
    unit.swap(w.partial);
    if (spec_.drop > 0 && p(rng_) < spec_.drop) {
      ++dropped_;
      continue;
    }
    // a bit of the unit before its end (a flipped end would join it to the next)
    if (spec_.flip > 0 && p(rng_) < spec_.flip && unit.size() >= 2) {
      const auto bit = std::uniform_int_distribution<std::size_t>(0, (unit.size() - 1) * 8 - 1)(rng_);
      unit[bit / 8] = static_cast<char>(unit[bit / 8] ^ (1 << (bit % 8)));
      ++flipped_;
    }
    w.held.emplace_back(t_s + spec_.delay_s, std::move(unit));
  }
  std::string out;
  while (!w.held.empty() && w.held.front().first <= t_s + 1e-12) {
    out += w.held.front().second;
    w.held.pop_front();
  }
  return out;
}

} // namespace rig::sim
