#pragma once
// A half-duplex serial bus on the host (one leg's RS-485 pair: the main board and the leg's three
// boards), in emulated time. Each node writes through its own righal::Serial; the bus sends the
// bytes it was given one after the other, each taking the time its baud gives a UART frame (8N1:
// 10 bits), and hands each byte, once sent, to every other node. Two nodes driving the pair at
// once collide: what the others receive of those bytes is garbled (the sum of both drivers, here
// their OR), and the collision is counted. The bus is busy while a byte is on it; utilization is
// busy time over elapsed time. Host only: tests and the emulated boards of sim-run --serve.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "righal/serial.hpp"

namespace righost {

class HalfDuplexBus {
 public:
  //! One node's UART on the bus.
  class Port final : public righal::Serial {
   public:
    int read() override {
      if (rx_.empty()) return -1;
      const std::uint8_t b = rx_.front();
      rx_.pop_front();
      return b;
    }
    std::size_t write(const char* data, std::size_t size) override {
      for (std::size_t k = 0; k < size; ++k) tx_.push_back(static_cast<std::uint8_t>(data[k]));
      return size;
    }
    //! Bytes given and not yet sent: this node is still driving the bus.
    [[nodiscard]] std::size_t pending() const { return tx_.size() + (on_wire_ ? 1 : 0); }

   private:
    friend class HalfDuplexBus;
    std::deque<std::uint8_t> rx_;
    std::deque<std::uint8_t> tx_;
    bool on_wire_ = false;  // a byte is being sent
    bool collided_ = false; // another driver overlapped it
    std::uint8_t byte_ = 0;
    std::uint64_t end_ns_ = 0; // when it has been sent
  };

  //! A bus at `baud` bits per second, 10 bits a byte.
  explicit HalfDuplexBus(std::uint32_t baud) : byte_ns_(10'000'000'000ull / baud) {}

  //! A new node; the bus keeps it (the reference stays valid).
  Port& attach() {
    ports_.push_back(std::make_unique<Port>());
    return *ports_.back();
  }

  //! Runs the bus to emulated time `now_us`: the bytes sent by then are delivered, in the order
  //! they end; a node's bytes follow each other back to back; bytes given since the last call
  //! start at the time of that call.
  void advance(std::uint64_t now_us) {
    const std::uint64_t now_ns = now_us * 1000;
    start_waiting();
    for (;;) {
      Port* next = nullptr;
      for (auto& p : ports_)
        if (p->on_wire_ && p->end_ns_ <= now_ns && (next == nullptr || p->end_ns_ < next->end_ns_)) next = p.get();
      if (next == nullptr) break;
      clock_ns_ = next->end_ns_;
      deliver(*next);
      start_waiting();
    }
    clock_ns_ = std::max(clock_ns_, now_ns);
  }

  //! Time with a byte on the wire since the start.
  [[nodiscard]] std::uint64_t busy_ns() const { return busy_ns_; }
  //! Bytes garbled by two drivers at once.
  [[nodiscard]] std::uint64_t collisions() const { return collisions_; }
  [[nodiscard]] std::uint64_t bytes_sent() const { return bytes_; }
  [[nodiscard]] std::uint64_t byte_ns() const { return byte_ns_; }

 private:
  // every idle node with bytes to send puts its next byte on the wire now
  void start_waiting() {
    for (auto& q : ports_) {
      if (q->on_wire_ || q->tx_.empty()) continue;
      q->on_wire_ = true;
      q->collided_ = false;
      q->byte_ = q->tx_.front();
      q->tx_.pop_front();
      q->end_ns_ = clock_ns_ + byte_ns_;
      for (auto& p : ports_)
        if (p != q && p->on_wire_) {
          // two drivers on the pair: each byte received is both at once
          const std::uint8_t mixed = static_cast<std::uint8_t>(p->byte_ | q->byte_);
          p->byte_ = q->byte_ = mixed;
          p->collided_ = q->collided_ = true;
        }
      busy_ns_ += q->end_ns_ - std::max(clock_ns_, std::min(busy_until_ns_, q->end_ns_));
      busy_until_ns_ = std::max(busy_until_ns_, q->end_ns_);
    }
  }

  // a byte has been sent: every other node receives it
  void deliver(Port& from) {
    for (auto& p : ports_)
      if (p.get() != &from) p->rx_.push_back(from.byte_);
    if (from.collided_) ++collisions_;
    from.on_wire_ = false;
    ++bytes_;
  }

  std::uint64_t byte_ns_;
  std::uint64_t clock_ns_ = 0;
  std::uint64_t busy_ns_ = 0;
  std::uint64_t busy_until_ns_ = 0;
  std::uint64_t collisions_ = 0;
  std::uint64_t bytes_ = 0;
  std::vector<std::unique_ptr<Port>> ports_;
};

} // namespace righost
