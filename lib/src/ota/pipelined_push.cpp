// One board's image pushed in chunks without waiting for each (rig/ota/pipelined_push.hpp).
#include "rig/ota/pipelined_push.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "rigfw/frame.hpp"
#include "rigfw/ota_service.hpp"

namespace rig::ota {

PipelinedPush::PipelinedPush(std::span<const std::uint8_t> image, std::uint32_t chunk_bytes, Options options)
    : image_(image.begin(), image.end()), chunk_bytes_(chunk_bytes), options_(options) {
  if (chunk_bytes_ == 0 || chunk_bytes_ > rigfw::max_payload_bytes - 4) throw std::invalid_argument("PipelinedPush: a chunk holds 1 to 236 bytes");
  if (options_.query_every == 0 || options_.ahead_chunks == 0 || options_.attempts < 1) throw std::invalid_argument("PipelinedPush: bad options");
}

void PipelinedPush::fail(std::string why) {
  phase_ = Phase::failed;
  error_ = std::move(why);
}

std::optional<PipelinedPush::Send> PipelinedPush::ask(rigfw::MessageId id, std::vector<std::uint8_t> payload) {
  waiting_ = true;
  sent_at_question_ = sent_;
  since_question_ = 0;
  ++questions_;
  return Send{{id, std::move(payload)}, true};
}

std::optional<PipelinedPush::Send> PipelinedPush::next() {
  if (phase_ == Phase::done || phase_ == Phase::failed) return std::nullopt;
  const auto size = static_cast<std::uint32_t>(image_.size());
  // while a question is out, chunks go on (the line stays busy) as far as the board may lag
  if (waiting_ && (phase_ != Phase::chunks || sent_ == size || sent_ - board_ >= options_.ahead_chunks * chunk_bytes_)) return std::nullopt;
  std::vector<std::uint8_t> u32(4);
  switch (phase_) {
    case Phase::start:
      rigfw::detail::put_u32(u32.data(), size);
      return ask(rigfw::MessageId::ota_start, u32);
    case Phase::chunks: {
      // a question after every query_every chunks, at the image's end, and when far enough ahead
      if (!waiting_ && (since_question_ >= options_.query_every || sent_ == size || sent_ - board_ >= options_.ahead_chunks * chunk_bytes_))
        return ask(rigfw::MessageId::ota_query, {});
      const std::uint32_t n = std::min(chunk_bytes_, size - sent_);
      std::vector<std::uint8_t> p(4);
      rigfw::detail::put_u32(p.data(), sent_);
      p.insert(p.end(), image_.begin() + sent_, image_.begin() + sent_ + n);
      sent_ += n;
      bytes_sent_ += n;
      ++since_question_;
      return Send{{rigfw::MessageId::ota_chunk, std::move(p)}, false};
    }
    case Phase::finish: return ask(rigfw::MessageId::ota_finish, {static_cast<std::uint8_t>(options_.force ? rigfw::ota_finish_force : 0)});
    case Phase::done:
    case Phase::failed: break;
  }
  return std::nullopt;
}

void PipelinedPush::answered(const BusProgress& p) {
  waiting_ = false;
  unanswered_ = 0;
  const auto size = static_cast<std::uint32_t>(image_.size());
  // a finish whose answer was lost, asked about: the board stopped receiving at the image's end,
  // which only a finish does
  if (std::exchange(finish_lost_, false) && p.status == rigfw::OtaStageStatus::not_started && p.next_offset == size) {
    phase_ = Phase::done;
    return;
  }
  if (p.status != rigfw::OtaStageStatus::ok) {
    if (phase_ == Phase::finish && p.check != rigfw::OtaCheck::ok)
      return fail(fmt::format("the board refused the image: {}", rigfw::ota_check_name(p.check)));
    return fail(fmt::format("the board answered {} at offset {}", rigfw::ota_stage_status_name(p.status), p.next_offset));
  }
  if (p.next_offset > size) return fail(fmt::format("the board asked for offset {}, past the image's {} bytes", p.next_offset, size));
  if (phase_ == Phase::finish) {
    phase_ = Phase::done;
    return;
  }
  board_ = p.next_offset;
  // the board has taken every frame before the question: what it lacks of those was lost
  if (board_ < sent_at_question_) sent_ = board_;
  phase_ = board_ == size ? Phase::finish : Phase::chunks;
}

void PipelinedPush::lost() {
  waiting_ = false;
  if (++unanswered_ >= options_.attempts) return fail(fmt::format("no answer to {} questions in a row", unanswered_));
  // asked again: a start (a repeat is answered with where things are), else a query
  if (phase_ == Phase::chunks || phase_ == Phase::finish) {
    // a lost finish is asked about as a query would be: the board's offset says
    since_question_ = options_.query_every;
    if (phase_ == Phase::finish) {
      phase_ = Phase::chunks;
      finish_lost_ = true;
    }
  }
}

} // namespace rig::ota
