#pragma once
// For the tests of a board on its bus (joint_link_test.cpp, hip_link_test.cpp, main_board_test.cpp): the main
// board's asking end (rigfw/link_requester.hpp) talking to one board in wire bytes, and the
// payloads of the parameter messages. A board is anything with a host serial `bus`, a
// rigfw::LinkPort `port` and a rigfw::LinkHandler `link`.
#include <doctest/doctest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rigfw/frame_decoder.hpp"
#include "rigfw/link_port.hpp"
#include "rigfw/link_requester.hpp"
#include "rigfw/param_messages.hpp"

namespace leg_bus_test {

struct Master {
  rigfw::LinkRequester req;
  std::vector<std::uint8_t> payload; // the last data reply's
  int frames = 0;                     // the frames the board sent in the last exchange

  explicit Master(std::uint8_t board_address) : req(rigfw::main_board_address, board_address, 40) {}

  // sends `n` wire bytes to the board, lets it answer, and takes what it wrote
  template <class Board>
  rigfw::LinkResponse exchange(Board& b, const std::uint8_t* wire, std::size_t n) {
    b.bus.incoming.insert(b.bus.incoming.end(), wire, wire + n);
    b.port.poll(b.bus, b.link);
    rigfw::LinkResponse last;
    rigfw::FrameDecoder d;
    frames = 0;
    for (char c : b.bus.sent)
      if (d.push(static_cast<std::uint8_t>(c)) == rigfw::FrameStatus::ok) {
        ++frames;
        last = req.receive(d.header(), d.payload());
        if (last.payload != nullptr) payload.assign(last.payload, last.payload + last.len);
      }
    b.bus.sent.clear();
    return last;
  }
  template <class Board>
  void greet(Board& b) {
    std::uint8_t wire[rigfw::max_wire_bytes];
    REQUIRE(exchange(b, wire, req.hello(wire)).result == rigfw::LinkResult::greeted);
  }
  template <class Board>
  rigfw::LinkResponse ask(Board& b, rigfw::MessageId id, const std::vector<std::uint8_t>& p = {}, bool ack = true) {
    std::uint8_t wire[rigfw::max_wire_bytes];
    return exchange(b, wire, req.request(id, p.data(), static_cast<std::uint8_t>(p.size()), ack, wire));
  }
};

inline std::vector<std::uint8_t> index_bytes(std::uint16_t i) { return {static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i >> 8)}; }
inline std::vector<std::uint8_t> set_bytes(std::uint16_t i, float v) {
  std::vector<std::uint8_t> p = index_bytes(i);
  const std::uint32_t b = rigfw::float_bits(v);
  for (int k = 0; k < 4; ++k) p.push_back(static_cast<std::uint8_t>(b >> (8 * k)));
  return p;
}
inline float value_of(const std::vector<std::uint8_t>& param_value) {
  return rigfw::bits_float(rigfw::detail::get_u32(param_value.data() + 3));
}

//! share/rig/NAME-params.json, the description the board was built from.
inline nlohmann::json description(const std::string& board) {
  std::ifstream in(std::string(RIG_SOURCE_SHARE) + "/" + board + "-params.json");
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

//! Every parameter listed, typed and read over the bus as the description says, then the one past
//! the end refused.
template <class Board>
void check_description(Master& m, Board& b, const nlohmann::json& d, std::uint16_t layout, std::size_t count) {
  CHECK(d.at("layout").get<int>() == layout);
  const auto& list = d.at("parameters");
  REQUIRE(list.size() == count);
  for (std::uint16_t i = 0; i < list.size(); ++i) {
    CAPTURE(i);
    REQUIRE(m.ask(b, rigfw::MessageId::param_list, index_bytes(i)).result == rigfw::LinkResult::done);
    REQUIRE(m.payload.size() >= 5);
    CHECK(rigfw::detail::get_u16(m.payload.data() + 2) == count);
    CHECK(std::string(m.payload.begin() + 5, m.payload.end()) == list[i].at("name").get<std::string>());
    const bool read_only = list[i].value("access", "read_write") == "read_only";
    CHECK(m.payload[4] == (read_only ? rigfw::param_type_read_only : rigfw::param_type_f32));
    REQUIRE(m.ask(b, rigfw::MessageId::param_get, index_bytes(i)).result == rigfw::LinkResult::done);
    CHECK(value_of(m.payload) == doctest::Approx(list[i].at("default").get<double>()).epsilon(1e-7));
  }
  const auto past = m.ask(b, rigfw::MessageId::param_get, index_bytes(static_cast<std::uint16_t>(count)));
  CHECK(past.result == rigfw::LinkResult::refused);
  CHECK(past.fault == rigfw::Fault::unknown_parameter);
}

} // namespace leg_bus_test
