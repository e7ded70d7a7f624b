// The schema table: ids by purpose, length checks, names, the schema hash; the link payloads.
#include <doctest/doctest.h>

#include <set>
#include <string>
#include <vector>

#include "rigfw/link_messages.hpp"
#include "rigfw/message_ids.hpp"

TEST_CASE("message ids: each group's ids lie in its range, none twice, names unique") {
  std::set<int> ids;
  std::set<std::string> names;
  for (const rigfw::MessageInfo& m : rigfw::message_table) {
    CHECK(ids.insert(static_cast<int>(m.id)).second);
    CHECK(names.insert(m.name).second);
    CHECK(rigfw::find_message(static_cast<uint8_t>(m.id)) == &m);
    CHECK(std::string(rigfw::message_name(static_cast<uint8_t>(m.id))) == m.name);
  }
  CHECK(rigfw::find_message(0x00) == nullptr);
  CHECK(rigfw::find_message(0xEF) == nullptr); // the end of the OTA range is kept free
  CHECK(rigfw::find_message(0xE0)->group == rigfw::MessageGroup::ota);
  CHECK(std::string(rigfw::message_name(0x7F)) == "unknown");
  CHECK(static_cast<int>(rigfw::MessageId::emergency_stop) == 0x30);
  CHECK(std::string(rigfw::fault_name(rigfw::Fault::stale_seq)) == "stale_seq");
}

TEST_CASE("message ids: a receiver's first check, id then length") {
  CHECK(rigfw::check_message(0x7F, 0) == rigfw::Fault::unknown_message);
  CHECK(rigfw::check_message(static_cast<uint8_t>(rigfw::MessageId::hello), rigfw::hello_bytes) == rigfw::Fault::none);
  CHECK(rigfw::check_message(static_cast<uint8_t>(rigfw::MessageId::hello), rigfw::hello_bytes - 1) == rigfw::Fault::bad_payload);
  CHECK(rigfw::check_message(static_cast<uint8_t>(rigfw::MessageId::keep_alive), 1) == rigfw::Fault::bad_payload);
  CHECK(rigfw::check_message(static_cast<uint8_t>(rigfw::MessageId::ping), 240) == rigfw::Fault::none);
  CHECK(rigfw::check_message(static_cast<uint8_t>(rigfw::MessageId::ack), rigfw::reply_bytes) == rigfw::Fault::none);
}

TEST_CASE("message ids: the schema hash is the CRC-32C of the tables written out row by row") {
  // the same rows serialised here into one buffer and hashed at once, at run time
  std::vector<uint8_t> rows = {static_cast<uint8_t>(rigfw::schema_version), static_cast<uint8_t>(rigfw::schema_version >> 8)};
  for (const rigfw::MessageInfo& m : rigfw::message_table) {
    rows.insert(rows.end(), {static_cast<uint8_t>(m.id), static_cast<uint8_t>(m.group), m.min_len, m.max_len});
    for (const char* c = m.name; *c != '\0'; ++c) rows.push_back(static_cast<uint8_t>(*c));
    rows.push_back(0);
  }
  for (const rigfw::FaultInfo& f : rigfw::fault_table) {
    rows.push_back(static_cast<uint8_t>(f.code));
    for (const char* c = f.name; *c != '\0'; ++c) rows.push_back(static_cast<uint8_t>(*c));
    rows.push_back(0);
  }
  CHECK(rigfw::schema_hash == rigfw::crc32c(rows.data(), rows.size()));
  // one changed length would give another hash
  rows[5] = static_cast<uint8_t>(rows[5] + 1);
  CHECK(rigfw::schema_hash != rigfw::crc32c(rows.data(), rows.size()));
}

TEST_CASE("link messages: HELLO and ACK/NACK round-trip, field by field at their offsets") {
  rigfw::Hello h;
  h.session = 0xBEEF;
  h.peer_session = 0x0102;
  h.next_seq = 0xFFFE;
  uint8_t b[rigfw::hello_bytes];
  REQUIRE(rigfw::put_hello(h, b) == rigfw::hello_bytes);
  CHECK(b[0] == static_cast<uint8_t>(rigfw::schema_version));
  CHECK(b[2] == static_cast<uint8_t>(rigfw::schema_hash));
  CHECK(b[6] == 0xEF);
  CHECK(b[7] == 0xBE);
  CHECK(b[11] == 0xFF);
  rigfw::Hello back;
  REQUIRE(rigfw::get_hello(b, sizeof b, back));
  CHECK(back.session == 0xBEEF);
  CHECK(back.peer_session == 0x0102);
  CHECK(back.next_seq == 0xFFFE);
  CHECK(rigfw::same_schema(back));
  back.schema_hash ^= 1u;
  CHECK_FALSE(rigfw::same_schema(back));
  CHECK_FALSE(rigfw::get_hello(b, sizeof b - 1, back));

  const rigfw::Reply r{0x1234, 0x5678, 0x24, rigfw::Fault::out_of_range, 7};
  uint8_t rb[rigfw::reply_bytes];
  REQUIRE(rigfw::put_reply(r, rb) == rigfw::reply_bytes);
  CHECK(rb[5] == 0x32);
  rigfw::Reply rr;
  REQUIRE(rigfw::get_reply(rb, sizeof rb, rr));
  CHECK(rr.session == 0x1234);
  CHECK(rr.seq == 0x5678);
  CHECK(rr.msg_id == 0x24);
  CHECK(rr.fault == rigfw::Fault::out_of_range);
  CHECK(rr.detail == 7);
}

TEST_CASE("link messages: a fresh session is never 0, also after 65535") {
  CHECK(rigfw::next_session(0) == 1);
  CHECK(rigfw::next_session(41) == 42);
  CHECK(rigfw::next_session(0xFFFF) == 1);
}
