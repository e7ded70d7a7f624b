#pragma once
// hal: a TCP client over the board's WiFi (the Nano 33 IoT's NINA-W102, as its WiFiClient: connect,
// write, read what is there, stop), non-blocking: every call returns at once.
#include <stddef.h>
#include <stdint.h>

namespace righal {

class TcpClient {
 public:
  enum class State : uint8_t { closed = 0, connecting = 1, connected = 2 };
  //! Opens a connection to `ip`:`port` (closing any other); state() says when it is up.
  virtual void connect(const uint8_t ip[4], uint16_t port) = 0;
  //! closed also when the peer closed it, or the connection failed.
  virtual State state() = 0;
  //! Queues up to `size` bytes; how many it took.
  virtual size_t write(const char* data, size_t size) = 0;
  //! Up to `size` bytes received: how many (0: none yet).
  virtual size_t read(uint8_t* out, size_t size) = 0;
  virtual void close() = 0;

 protected:
  ~TcpClient() = default;
};

} // namespace righal
