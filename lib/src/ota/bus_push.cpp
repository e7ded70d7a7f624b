// One board's update pushed over the bus (rig/ota/bus_push.hpp).
#include "rig/ota/bus_push.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "rigfw/frame.hpp"
#include "rigfw/ota_service.hpp"
#include "rigfw/ota_slot_check.hpp"

namespace rig::ota {

namespace {

std::vector<std::uint8_t> u32_bytes(std::uint32_t v) {
  std::vector<std::uint8_t> b(4);
  rigfw::detail::put_u32(b.data(), v);
  return b;
}

} // namespace

bool read_progress(std::span<const std::uint8_t> payload, BusProgress& p) {
  if (payload.size() != 6) return false;
  p.status = static_cast<rigfw::OtaStageStatus>(payload[0]);
  p.next_offset = rigfw::detail::get_u32(payload.data() + 1);
  p.check = static_cast<rigfw::OtaCheck>(payload[5]);
  return true;
}

BusPush::BusPush(std::span<const std::uint8_t> image, std::uint32_t chunk_bytes, Options options)
    : image_(image.begin(), image.end()), chunk_bytes_(chunk_bytes), options_(options) {
  if (chunk_bytes_ == 0 || chunk_bytes_ > rigfw::max_payload_bytes - 4) throw std::invalid_argument("BusPush: a chunk holds 1 to 236 bytes");
  if (options_.attempts < 1) throw std::invalid_argument("BusPush: attempts must be at least 1");
  if (options_.resume) {
    phase_ = Phase::query;
    resume_ = Phase::chunks;
    resuming_ = true;
  }
}

BusPush::Request BusPush::next() {
  switch (phase_) {
    case Phase::start: return {rigfw::MessageId::ota_start, u32_bytes(image_bytes())};
    case Phase::chunks: {
      const std::uint32_t n = std::min(chunk_bytes_, image_bytes() - offset_);
      std::vector<std::uint8_t> p = u32_bytes(offset_);
      p.insert(p.end(), image_.begin() + offset_, image_.begin() + offset_ + n);
      bytes_sent_ += n;
      return {rigfw::MessageId::ota_chunk, std::move(p)};
    }
    case Phase::query: return {rigfw::MessageId::ota_query, {}};
    case Phase::finish: {
      std::uint8_t flags = 0;
      if (options_.force) flags |= rigfw::ota_finish_force;
      if (options_.host_confirms) flags |= rigfw::ota_finish_host_confirms;
      return {rigfw::MessageId::ota_finish, {flags}};
    }
    case Phase::done:
    case Phase::failed: break;
  }
  throw std::logic_error("BusPush::next: the push has ended");
}

void BusPush::answered(const BusProgress& p) {
  unanswered_ = 0;
  // a resumed push's first question: no transfer under way on the board, so from the start
  if (std::exchange(resuming_, false) && p.status == rigfw::OtaStageStatus::not_started) {
    phase_ = Phase::start;
    return;
  }
  const Phase was = phase_ == Phase::query ? resume_ : phase_;
  // a finish whose answer was lost: the board stopped receiving at the image's end, which only a
  // finish does (whether it marked the image to test, the next boot's check and a status tell)
  if (phase_ == Phase::query && was == Phase::finish && p.status == rigfw::OtaStageStatus::not_started && p.next_offset == image_bytes()) {
    phase_ = Phase::done;
    return;
  }
  // a chunk not at the board's offset (a late answer crossed a query): go on from where it is
  if (p.status == rigfw::OtaStageStatus::wrong_offset && was == Phase::chunks && p.next_offset <= image_bytes()) {
    offset_ = p.next_offset;
    phase_ = Phase::chunks;
    return;
  }
  if (p.status != rigfw::OtaStageStatus::ok) {
    if (was == Phase::finish && p.check != rigfw::OtaCheck::ok)
      return fail(fmt::format("the board refused the image: {}", rigfw::ota_check_name(p.check)));
    return fail(fmt::format("the board answered {} at offset {}", rigfw::ota_stage_status_name(p.status), p.next_offset));
  }
  if (p.next_offset > image_bytes()) return fail(fmt::format("the board asked for offset {}, past the image's {} bytes", p.next_offset, image_bytes()));
  offset_ = p.next_offset;
  if (was == Phase::finish && phase_ != Phase::query) {
    phase_ = Phase::done;
    return;
  }
  // after start, a chunk or a query: the next chunk, or finish once the board has it all
  phase_ = offset_ < image_bytes() ? Phase::chunks : Phase::finish;
}

void BusPush::refused(rigfw::Fault fault) { fail(fmt::format("the board refused the update: {}", rigfw::fault_name(fault))); }

void BusPush::lost() {
  if (++unanswered_ >= options_.attempts) return fail(fmt::format("no answer to {} requests in a row", unanswered_));
  // a lost start is sent again (a repeat is answered with where things are); anything else: ask
  if (phase_ == Phase::start) return;
  if (phase_ != Phase::query) resume_ = phase_;
  phase_ = Phase::query;
}

void BusPush::fail(std::string why) {
  phase_ = Phase::failed;
  error_ = std::move(why);
}

} // namespace rig::ota
