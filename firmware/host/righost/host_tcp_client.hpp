#pragma once
// The emulated boards' WiFi (righal/tcp_client.hpp) on the host: a real TCP connection (over
// loopback to ota-push's image server, say), its bytes handed to the board at most at
// `bytes_per_s` of the board's clock, as the NINA-W102 and its SPI link would (about 100 kB/s).
// When the board asks for bytes the link's rate allows and none have arrived yet, it waits up to
// `wait_ms` of wall time for them: the emulated board stands still meanwhile, so the fetch's
// emulated time is the rate's and the flash's, whatever the host machine's load. Host only.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include "righal/clock.hpp"
#include "righal/tcp_client.hpp"

namespace righost {

class HostTcpClient final : public righal::TcpClient {
 public:
  explicit HostTcpClient(righal::Clock& clock, std::uint32_t bytes_per_s = 100'000, int wait_ms = 500)
      : clock_(clock), bytes_per_s_(bytes_per_s), wait_ms_(wait_ms) {}
  ~HostTcpClient() { close(); }
  HostTcpClient(const HostTcpClient&) = delete;
  HostTcpClient& operator=(const HostTcpClient&) = delete;

  void connect(const std::uint8_t ip[4], std::uint16_t port) override {
    close();
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) return;
    const int one = 1;
    (void)::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    std::memcpy(&a.sin_addr.s_addr, ip, 4);
    const int r = ::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    state_ = r == 0 ? State::connected : errno == EINPROGRESS ? State::connecting : State::closed;
    if (state_ == State::closed) close();
    last_us_ = clock_.now_us();
    tokens_ = 0;
  }

  State state() override {
    if (state_ == State::connecting) {
      // a loopback connection is made (or refused) at once: wait for it as for bytes
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, wait_ms_) > 0) {
        int err = 0;
        socklen_t len = sizeof err;
        (void)::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len);
        if (err == 0) state_ = State::connected;
        else close();
      }
    }
    return state_;
  }

  std::size_t write(const char* data, std::size_t size) override {
    if (state_ != State::connected) return 0;
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = ::send(fd_, data + done, size - done, MSG_NOSIGNAL);
      if (n <= 0) {
        if (n < 0 && errno == EAGAIN) {
          pollfd p{fd_, POLLOUT, 0};
          if (::poll(&p, 1, wait_ms_) > 0) continue;
        }
        close();
        break;
      }
      done += static_cast<std::size_t>(n);
    }
    return done;
  }

  std::size_t read(std::uint8_t* out, std::size_t size) override {
    if (state_ != State::connected) return 0;
    // what the link's rate has delivered since the last read (at most 1 kB ahead)
    const std::uint32_t now = clock_.now_us();
    tokens_ = std::min<std::uint64_t>(tokens_ + static_cast<std::uint64_t>(now - last_us_) * bytes_per_s_ / 1'000'000u, 1024);
    last_us_ = now;
    // the NINA hands bytes over in SPI transfers of up to 64: nothing until one is due (and no
    // system call on every 10 us step of the board)
    const std::size_t allowed = std::min<std::size_t>(size, tokens_);
    if (allowed == 0 || allowed < std::min<std::size_t>(size, 64)) return 0;
    ssize_t n = ::recv(fd_, out, allowed, MSG_DONTWAIT);
    if (n < 0 && errno == EAGAIN) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, wait_ms_) > 0) n = ::recv(fd_, out, allowed, MSG_DONTWAIT);
      else return 0;
    }
    if (n <= 0) {
      if (n == 0 || errno != EAGAIN) close();
      return 0;
    }
    tokens_ -= static_cast<std::uint64_t>(n);
    return static_cast<std::size_t>(n);
  }

  void close() override {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    state_ = State::closed;
  }

 private:
  righal::Clock& clock_;
  std::uint32_t bytes_per_s_;
  int wait_ms_;
  int fd_ = -1;
  State state_ = State::closed;
  std::uint32_t last_us_ = 0;
  std::uint64_t tokens_ = 0;
};

} // namespace righost
