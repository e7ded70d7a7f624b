#pragma once
// The board's side of an update over WiFi (paper section 2.2: a message from the main computer
// makes the joint fetch its new firmware from a server): told the server's address, the image's
// path and size (ota_fetch), the board asks for the image in ranges over HTTP/1.1 (GET with
// Range: bytes=S-E, S always the transfer's next offset, rigfw/ota_transfer.hpp), writes each
// body into the secondary slot as it comes, and once the whole image is in, checks it and marks
// it to test (the transfer's finish). A connection cut (closed, refused, or silent for
// silence_ms) is counted and followed by a new one after retry_ms, asking from the board's
// offset: nothing it has is asked for again; max_failed_connects in a row that never got a
// response fail it (no_server). A response that is not the range asked for (a status other than
// 206, or 200 for the whole image from offset 0; another Content-Range) fails the fetch, and so
// does the board going READY or RUNNING (busy: a flash write would stall its control loop).
// The host follows it with ota_fetch_status (ota_fetch_state: OtaFetchReport).
#include <stddef.h>
#include <stdint.h>

#include "rigfw/frame.hpp"
#include "rigfw/ota_transfer.hpp"
#include "righal/flash.hpp"
#include "righal/image_verifier.hpp"
#include "righal/tcp_client.hpp"

namespace rigfw {

//! Where the image is: ota_fetch's payload, ip:4 port:u16 image_bytes:u32 flags:u8 path (the rest).
struct OtaFetchRequest {
  uint8_t ip[4] = {};
  uint16_t port = 0;
  uint32_t image_bytes = 0;
  uint8_t flags = 0;         //!< ota_finish's flags (force, host confirms)
  char path[224] = {};       //!< "/joint-1.4.0.rigimg", not 0-terminated on the wire
  uint8_t path_len = 0;
};
inline constexpr size_t ota_fetch_fixed_bytes = 11;

//! ota_fetch's payload; false when it is too short or the path is not absolute.
inline bool get_fetch_request(const uint8_t* p, uint8_t len, OtaFetchRequest& r) {
  if (len <= ota_fetch_fixed_bytes || len - ota_fetch_fixed_bytes > sizeof r.path || p[ota_fetch_fixed_bytes] != '/') return false;
  for (int k = 0; k < 4; ++k) r.ip[k] = p[k];
  r.port = detail::get_u16(p + 4);
  r.image_bytes = detail::get_u32(p + 6);
  r.flags = p[10];
  r.path_len = static_cast<uint8_t>(len - ota_fetch_fixed_bytes);
  for (uint8_t k = 0; k < r.path_len; ++k) r.path[k] = static_cast<char>(p[ota_fetch_fixed_bytes + k]);
  return true;
}

enum class OtaFetchState : uint8_t { idle = 0, connecting = 1, fetching = 2, finished = 3, failed = 4 };

//! What ota_fetch_status answers (ota_fetch_state, 18 bytes).
struct OtaFetchReport {
  OtaFetchState state = OtaFetchState::idle;
  OtaStageStatus status = OtaStageStatus::ok; //!< the finish's, or what failed the fetch
  uint32_t next_offset = 0;
  OtaCheck check = OtaCheck::ok;              //!< why the finish refused the image
  uint16_t http_status = 0;                   //!< the last response's status code
  uint16_t cuts = 0;                          //!< connections lost mid-response (or never made)
  uint32_t body_bytes = 0;                    //!< image bytes received, all responses
};
inline constexpr size_t ota_fetch_state_bytes = 18;

inline size_t put_fetch_report(uint8_t* out, const OtaFetchReport& r) {
  out[0] = static_cast<uint8_t>(r.state);
  out[1] = static_cast<uint8_t>(r.status);
  detail::put_u32(out + 2, r.next_offset);
  out[6] = static_cast<uint8_t>(r.check);
  detail::put_u16(out + 7, r.http_status);
  detail::put_u16(out + 9, r.cuts);
  detail::put_u32(out + 11, r.body_bytes);
  out[15] = out[16] = out[17] = 0;
  return ota_fetch_state_bytes;
}

class OtaFetch {
 public:
  static constexpr uint32_t range_bytes = 4096; //!< asked for at a time
  static constexpr uint32_t retry_ms = 100;     //!< after a cut, before the next connection
  static constexpr uint32_t silence_ms = 2000;  //!< nothing received this long: a cut
  static constexpr uint16_t max_failed_connects = 50; //!< connections in a row with no response: no server

  //! A fetch of `r`: staging begins (the transfer's start, whose status this is); with the flag
  //! ota_fetch_resume, a transfer of an image of this size under way goes on from its offset
  //! (ota-push --resume: the server is another, the bytes the board has are the same image's).
  OtaStageStatus start(const OtaFetchRequest& r, OtaTransfer& t, righal::Flash& flash) {
    const bool go_on = (r.flags & ota_fetch_resume) != 0 && t.stager().receiving() && t.stager().image_bytes() == r.image_bytes;
    const OtaTransferReply s = go_on ? t.query() : t.start(flash, r.image_bytes);
    const uint16_t cuts = go_on ? report_.cuts : 0;
    const uint32_t body = go_on ? report_.body_bytes : 0;
    report_ = OtaFetchReport{};
    report_.cuts = cuts;
    report_.body_bytes = body;
    responded_ = false;
    failed_connects_ = 0;
    if (s.status != OtaStageStatus::ok) return s.status;
    request_ = r;
    report_.state = OtaFetchState::connecting;
    step_ = Step::pause;
    connect_now_ = true;
    return s.status;
  }

  //! One pass of the board's loop at `now_ms`: connect, ask, take the body, finish; `active`:
  //! the board is READY or RUNNING, which ends the fetch (busy).
  void poll(righal::TcpClient& net, OtaTransfer& t, righal::Flash& flash, OtaBoard board, righal::ImageVerifier& verifier, uint32_t now_ms,
            bool active) {
    if (report_.state != OtaFetchState::connecting && report_.state != OtaFetchState::fetching) return;
    if (active) return fail(net, OtaStageStatus::busy);
    report_.next_offset = t.stager().next_offset();
    switch (step_) {
      case Step::pause:
        if (!connect_now_ && now_ms - since_ms_ < retry_ms) return;
        connect_now_ = false;
        net.connect(request_.ip, request_.port);
        report_.state = OtaFetchState::connecting;
        mark(Step::connecting, now_ms);
        return;
      case Step::connecting: {
        const righal::TcpClient::State s = net.state();
        if (s == righal::TcpClient::State::connected) return ask(net, now_ms);
        if (s == righal::TcpClient::State::closed || now_ms - since_ms_ >= silence_ms) return cut(net, now_ms);
        return;
      }
      case Step::head: return read_head(net, t, flash, board, verifier, now_ms);
      case Step::body: return read_body(net, t, flash, board, verifier, now_ms);
    }
  }

  [[nodiscard]] const OtaFetchReport& report() const { return report_; }

 private:
  enum class Step : uint8_t { pause, connecting, head, body };

  void mark(Step s, uint32_t now_ms) {
    step_ = s;
    since_ms_ = now_ms;
  }
  void cut(righal::TcpClient& net, uint32_t now_ms) {
    net.close();
    ++report_.cuts;
    if (!responded_ && ++failed_connects_ >= max_failed_connects) return fail(net, OtaStageStatus::no_server);
    responded_ = false;
    mark(Step::pause, now_ms);
  }
  void fail(righal::TcpClient& net, OtaStageStatus why) {
    net.close();
    report_.state = OtaFetchState::failed;
    report_.status = why;
  }

  // the request for the next range: from the board's offset to a range on, or the image's end
  void ask(righal::TcpClient& net, uint32_t now_ms) {
    const uint32_t from = report_.next_offset;
    uint32_t to = from + range_bytes;
    if (to > request_.image_bytes) to = request_.image_bytes;
    char line[400];
    size_t n = 0;
    const auto put = [&](const char* s) {
      while (*s != 0 && n < sizeof line) line[n++] = *s++;
    };
    const auto put_number = [&](uint32_t v) {
      char digits[10];
      int k = 0;
      do digits[k++] = static_cast<char>('0' + v % 10);
      while ((v /= 10) != 0 && k < 10);
      while (k > 0 && n < sizeof line) line[n++] = digits[--k];
    };
    put("GET ");
    for (uint8_t k = 0; k < request_.path_len && n < sizeof line; ++k) line[n++] = request_.path[k];
    put(" HTTP/1.1\r\nHost: ");
    for (int k = 0; k < 4; ++k) {
      put_number(request_.ip[k]);
      put(k < 3 ? "." : ":");
    }
    put_number(request_.port);
    put("\r\nRange: bytes=");
    put_number(from);
    put("-");
    put_number(to - 1);
    put("\r\n\r\n");
    if (net.write(line, n) != n) return cut(net, now_ms);
    range_from_ = from;
    range_to_ = to;
    head_len_ = 0;
    report_.state = OtaFetchState::fetching;
    mark(Step::head, now_ms);
  }

  // the status line and headers, up to the blank line; what follows is the body's
  void read_head(righal::TcpClient& net, OtaTransfer& t, righal::Flash& flash, OtaBoard board, righal::ImageVerifier& verifier, uint32_t now_ms) {
    const size_t n = net.read(reinterpret_cast<uint8_t*>(head_ + head_len_), sizeof head_ - head_len_);
    if (n == 0) {
      if (net.state() == righal::TcpClient::State::closed || now_ms - since_ms_ >= silence_ms) cut(net, now_ms);
      return;
    }
    since_ms_ = now_ms;
    responded_ = true;
    failed_connects_ = 0;
    head_len_ = static_cast<uint16_t>(head_len_ + n);
    size_t end = 0;
    for (size_t k = 3; k < head_len_ && end == 0; ++k)
      if (head_[k - 3] == '\r' && head_[k - 2] == '\n' && head_[k - 1] == '\r' && head_[k] == '\n') end = k + 1;
    if (end == 0) {
      if (head_len_ == sizeof head_) fail(net, OtaStageStatus::rejected); // headers longer than any server of ours sends
      return;
    }
    if (!parse_head(end)) return fail(net, OtaStageStatus::rejected);
    step_ = Step::body;
    // the body's first bytes came with the head
    if (head_len_ > end) take(net, t, flash, board, verifier, reinterpret_cast<const uint8_t*>(head_ + end), head_len_ - end, now_ms);
  }

  void read_body(righal::TcpClient& net, OtaTransfer& t, righal::Flash& flash, OtaBoard board, righal::ImageVerifier& verifier, uint32_t now_ms) {
    uint8_t buffer[64];
    const uint32_t want = range_to_ - range_from_ - body_done_;
    const size_t n = net.read(buffer, want < sizeof buffer ? want : sizeof buffer);
    if (n == 0) {
      if (net.state() == righal::TcpClient::State::closed || now_ms - since_ms_ >= silence_ms) cut(net, now_ms);
      return;
    }
    take(net, t, flash, board, verifier, buffer, n, now_ms);
  }

  // body bytes into the slot; at the range's end the next one, or the finish
  void take(righal::TcpClient& net, OtaTransfer& t, righal::Flash& flash, OtaBoard board, righal::ImageVerifier& verifier, const uint8_t* data,
            size_t n, uint32_t now_ms) {
    since_ms_ = now_ms;
    const uint32_t left = range_to_ - range_from_ - body_done_;
    if (n > left) n = left; // a server sending past its Content-Length: the rest is not ours
    const OtaTransferReply r = t.chunk(flash, range_from_ + body_done_, data, static_cast<uint32_t>(n));
    if (r.status != OtaStageStatus::ok) return fail(net, r.status);
    body_done_ += static_cast<uint32_t>(n);
    report_.body_bytes += static_cast<uint32_t>(n);
    report_.next_offset = r.next_offset;
    if (body_done_ < range_to_ - range_from_) return;
    if (r.next_offset < request_.image_bytes) return ask(net, now_ms); // the same connection (keep-alive)
    net.close();
    const OtaTransferReply f = t.finish(flash, board, verifier, (request_.flags & ota_finish_force) != 0,
                                        (request_.flags & ota_finish_host_confirms) != 0);
    report_.status = f.status;
    report_.check = f.check;
    report_.state = f.status == OtaStageStatus::ok ? OtaFetchState::finished : OtaFetchState::failed;
  }

  // "HTTP/1.1 206 ..." and, for 206, "Content-Range: bytes FROM-TO/SIZE" naming the range asked
  bool parse_head(size_t end) {
    body_done_ = 0;
    if (end < 12 || head_[0] != 'H' || head_[4] != '/') return false;
    const char* p = head_;
    while (*p != ' ' && p < head_ + end) ++p;
    uint32_t code = 0;
    for (++p; p < head_ + end && *p >= '0' && *p <= '9'; ++p) code = code * 10 + static_cast<uint32_t>(*p - '0');
    report_.http_status = static_cast<uint16_t>(code);
    if (code == 200) {
      // the whole image: good only when the range asked began at 0
      if (range_from_ != 0) return false;
      range_to_ = request_.image_bytes;
      return true;
    }
    if (code != 206) return false;
    uint32_t from = 0, to = 0, size = 0;
    if (!find_content_range(end, from, to, size)) return false;
    return from == range_from_ && to + 1 == range_to_ && size == request_.image_bytes;
  }

  bool find_content_range(size_t end, uint32_t& from, uint32_t& to, uint32_t& size) const {
    static const char key[] = "content-range: bytes ";
    const size_t key_len = sizeof key - 1;
    for (size_t at = 0; at + key_len < end; ++at) {
      bool match = at == 0 || head_[at - 1] == '\n';
      for (size_t k = 0; k < key_len && match; ++k) {
        char c = head_[at + k];
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
        match = c == key[k];
      }
      if (!match) continue;
      size_t i = at + key_len;
      const auto number = [&](uint32_t& v, char after) {
        v = 0;
        const size_t first = i;
        while (i < end && head_[i] >= '0' && head_[i] <= '9') v = v * 10 + static_cast<uint32_t>(head_[i++] - '0');
        if (i == first || i >= end || head_[i] != after) return false;
        ++i;
        return true;
      };
      return number(from, '-') && number(to, '/') && number(size, '\r');
    }
    return false;
  }

  OtaFetchRequest request_;
  OtaFetchReport report_;
  Step step_ = Step::pause;
  bool connect_now_ = false;
  bool responded_ = false;       // this connection has had a response's bytes
  uint16_t failed_connects_ = 0; // connections in a row without any
  uint32_t since_ms_ = 0;
  uint32_t range_from_ = 0, range_to_ = 0, body_done_ = 0;
  char head_[512] = {};
  uint16_t head_len_ = 0;
};

} // namespace rigfw
