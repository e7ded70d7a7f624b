// rigfw::store_record / load_record on a fake NOR flash (erase sets 0xFF, a write can only clear
// bits): a joint's settings round-trip; erased, foreign and damaged records do not load; and a
// store cut by a power loss before each of its flash operations in turn never loads as a mixture
// (the MCUboot simulator's test, doc/design.md).
#include <cstdint>
#include <cstring>
#include <vector>

#include <doctest/doctest.h>

#include "joint/settings.hpp"
#include "rigfw/stored_record.hpp"

namespace {

struct FakeFlash final : righal::Flash {
  std::vector<std::uint8_t> bytes = std::vector<std::uint8_t>(1024, 0xFF);
  std::uint32_t erase_bytes = 256;
  std::uint32_t write_bytes = 4;
  int operations = 0;  //!< erases and writes done
  int power_left = -1; //!< operations until the power fails (-1: never)
  int overwrites = 0;  //!< bytes written that were not erased
  std::uint32_t size() override { return static_cast<std::uint32_t>(bytes.size()); }
  std::uint32_t erase_unit() override { return erase_bytes; }
  std::uint32_t write_unit() override { return write_bytes; }
  bool powered() {
    if (power_left == 0) return false;
    if (power_left > 0) --power_left;
    ++operations;
    return true;
  }
  righal::FlashResult erase(std::uint32_t offset) override {
    if (offset % erase_bytes != 0) return righal::FlashResult::misaligned;
    if (offset + erase_bytes > size()) return righal::FlashResult::out_of_range;
    if (!powered()) return righal::FlashResult::failed;
    std::memset(bytes.data() + offset, 0xFF, erase_bytes);
    return righal::FlashResult::ok;
  }
  righal::FlashResult write(std::uint32_t offset, const std::uint8_t* data, std::uint32_t n) override {
    if (offset % write_bytes != 0 || n % write_bytes != 0) return righal::FlashResult::misaligned;
    if (offset + n > size()) return righal::FlashResult::out_of_range;
    if (!powered()) return righal::FlashResult::failed;
    for (std::uint32_t k = 0; k < n; ++k) {
      overwrites += bytes[offset + k] != 0xFF;
      bytes[offset + k] &= data[k];
    }
    return righal::FlashResult::ok;
  }
  righal::FlashResult read(std::uint32_t offset, std::uint8_t* data, std::uint32_t n) override {
    if (offset + n > size()) return righal::FlashResult::out_of_range;
    std::memcpy(data, bytes.data() + offset, n);
    return righal::FlashResult::ok;
  }
};

joint::Settings settings(float k0) {
  joint::Settings s;
  s.leg = 2;
  s.joint = 1;
  s.link_zero_counts = 16380;
  s.motor_zero_counts = 5;
  s.K_state[0] = k0;
  s.K_state[1] = 4.220591f;
  s.K_state[2] = 413.76083f;
  s.K_integral = -1010.9695f;
  s.spring_extension_max_rad = 0.3f;
  return s;
}

bool same(const joint::Settings& a, const joint::Settings& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

} // namespace

TEST_CASE("a joint's settings round-trip through flash, for write units of 1 to 64 bytes") {
  for (std::uint32_t unit : {1u, 4u, 8u, 64u}) {
    CAPTURE(unit);
    FakeFlash f;
    f.write_bytes = unit;
    const joint::Settings s = settings(-153.2865f);
    REQUIRE(joint::store_settings(f, 256, s) == righal::FlashResult::ok);
    CHECK(f.overwrites == 0);
    joint::Settings back;
    REQUIRE(joint::load_settings(f, 256, back) == rigfw::RecordStatus::ok);
    CHECK(same(back, s));
    // into an app's configuration
    joint::Config<double> c;
    joint::apply_settings(back, c);
    CHECK(c.link_encoder.zero_counts == 16380);
    CHECK(c.motor_encoder.zero_counts == 5);
    CHECK(c.gains.K_state[0] == doctest::Approx(-153.2865));
    CHECK(c.gains.K_integral == doctest::Approx(-1010.9695));
    CHECK(c.spring_extension_max_rad == doctest::Approx(0.3));
    // the bytes beyond the record's padding are untouched
    const std::uint32_t padded = (rigfw::record_bytes<joint::Settings>() + unit - 1) / unit * unit;
    for (std::uint32_t k = 256 + padded; k < 512; ++k) REQUIRE(f.bytes[k] == 0xFF);
  }
  FakeFlash big;
  big.write_bytes = 128;
  CHECK(joint::store_settings(big, 0, settings(1)) == righal::FlashResult::misaligned);
}

TEST_CASE("erased, foreign, damaged and misplaced records") {
  FakeFlash f;
  joint::Settings s = settings(7);
  const joint::Settings untouched = s;
  CHECK(joint::load_settings(f, 0, s) == rigfw::RecordStatus::empty);
  CHECK(same(s, untouched));
  // a record of another layout
  REQUIRE(rigfw::store_record(f, 0, 2, settings(1)) == righal::FlashResult::ok);
  CHECK(joint::load_settings(f, 0, s) == rigfw::RecordStatus::wrong_layout);
  // one bit of the payload flipped, then one of the crc
  REQUIRE(joint::store_settings(f, 0, settings(1)) == righal::FlashResult::ok);
  f.bytes[rigfw::record_header_bytes + 10] ^= 0x10;
  CHECK(joint::load_settings(f, 0, s) == rigfw::RecordStatus::corrupt);
  f.bytes[rigfw::record_header_bytes + 10] ^= 0x10;
  f.bytes[rigfw::record_bytes<joint::Settings>() - 1] ^= 0x01;
  CHECK(joint::load_settings(f, 0, s) == rigfw::RecordStatus::corrupt);
  CHECK(same(s, untouched));
  // not on an erase unit; beyond the end
  CHECK(joint::store_settings(f, 100, settings(1)) == righal::FlashResult::misaligned);
  CHECK(joint::store_settings(f, 1024, settings(1)) == righal::FlashResult::out_of_range);
  CHECK(joint::load_settings(f, 1020, s) == rigfw::RecordStatus::flash_error);
}

TEST_CASE("a power loss before any one operation of a store never loads as a mixture") {
  const joint::Settings old_s = settings(-1.0f), new_s = settings(-2.0f);
  for (std::uint32_t unit : {1u, 4u, 16u}) {
    FakeFlash clean;
    clean.write_bytes = unit;
    REQUIRE(joint::store_settings(clean, 0, old_s) == righal::FlashResult::ok);
    clean.operations = 0;
    FakeFlash count = clean;
    REQUIRE(joint::store_settings(count, 0, new_s) == righal::FlashResult::ok);
    const int total = count.operations;
    REQUIRE(total >= 3); // an erase, and the crc's write after the rest
    for (int cut = 0; cut <= total; ++cut) {
      CAPTURE(unit);
      CAPTURE(cut);
      FakeFlash f = clean;
      f.power_left = cut;
      const righal::FlashResult stored = joint::store_settings(f, 0, new_s);
      CHECK((stored == righal::FlashResult::ok) == (cut == total));
      joint::Settings back = settings(0);
      const rigfw::RecordStatus st = joint::load_settings(f, 0, back);
      if (cut == 0) {
        CHECK(st == rigfw::RecordStatus::ok); // nothing happened yet
        CHECK(same(back, old_s));
      } else if (cut == total) {
        CHECK(st == rigfw::RecordStatus::ok);
        CHECK(same(back, new_s));
      } else {
        CHECK(st != rigfw::RecordStatus::ok);
        CHECK(same(back, settings(0)));
      }
    }
  }
}
