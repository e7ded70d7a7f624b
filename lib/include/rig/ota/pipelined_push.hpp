#pragma once
// One board's image pushed in chunks without waiting for each chunk's answer, for a link that
// reaches the board directly (a UART at 115200 baud, say): the chunks go as fast as the line
// takes them, each sent once and answered by nobody, and every `query_every` chunks an ota_query
// asks the board where it is, the chunks going on while it is out. The link keeps frames in order and the board takes them in order,
// so a query's answer covers every chunk sent before it: an offset short of those is chunks lost,
// and the push goes back to the board's offset (the board's word, never a guess). No more than
// `ahead_chunks` go past the last offset the board named. start -> chunks -> finish; it fails on
// a status that is not ok and after `attempts` unanswered questions in a row. A finish whose
// answer was lost is taken as done when the board has stopped receiving at the image's end
// (as rig/ota/bus_push.hpp does): whether it marked the image to test, ota_status or the next
// boot tells. The stop-and-wait push through the main board is rig/ota/bus_push.hpp.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rig/ota/bus_push.hpp"

namespace rig::ota {

class PipelinedPush {
 public:
  struct Options {
    bool force = false;
    std::uint32_t query_every = 8;   //!< chunks between questions
    std::uint32_t ahead_chunks = 16; //!< chunks past the board's last offset, at most
    int attempts = 5;
  };
  //! A frame to send: `answered` when the push waits for its answer (start, a query, finish).
  struct Send {
    BusPush::Request request;
    bool answered = false;
  };

  PipelinedPush(std::span<const std::uint8_t> image, std::uint32_t chunk_bytes, Options options);

  //! The next frame to send now, or none: the board lags too far behind, the last chunk and the
  //! question after it are out, or the push has ended.
  std::optional<Send> next();
  //! The board's ota_progress to the question out.
  void answered(const BusProgress& p);
  //! The question out went unanswered.
  void lost();

  [[nodiscard]] bool done() const { return phase_ == Phase::done; }
  [[nodiscard]] bool failed() const { return phase_ == Phase::failed; }
  [[nodiscard]] const std::string& error() const { return error_; }
  //! Image bytes sent in chunks, resent ones included.
  [[nodiscard]] std::uint64_t bytes_sent() const { return bytes_sent_; }
  //! Questions asked (start, queries and finish).
  [[nodiscard]] std::uint64_t questions() const { return questions_; }

 private:
  enum class Phase { start, chunks, finish, done, failed };
  void fail(std::string why);
  std::optional<Send> ask(rigfw::MessageId id, std::vector<std::uint8_t> payload);

  std::vector<std::uint8_t> image_;
  std::uint32_t chunk_bytes_;
  Options options_;
  Phase phase_ = Phase::start;
  bool waiting_ = false;           // a question is out
  std::uint32_t sent_ = 0;         // the next offset to send
  std::uint32_t sent_at_question_ = 0;
  std::uint32_t board_ = 0;        // the board's offset, as it last said
  std::uint32_t since_question_ = 0;
  int unanswered_ = 0;
  bool finish_lost_ = false;       // the finish went unanswered: a query asks whether it was done
  std::uint64_t bytes_sent_ = 0;
  std::uint64_t questions_ = 0;
  std::string error_;
};

} // namespace rig::ota
