#pragma once
// ota-push's image server for updates over WiFi (paper section 2.2: the joint fetches its new
// firmware from a server): HTTP/1.1 over TCP (Boost.Beast), on a thread of its own, serving one
// image at one path. GET with `Range: bytes=FROM-TO` answers 206 with that part and its
// Content-Range, so a board whose connection was cut asks from its own offset; GET without a
// Range answers 200 with the whole image; a range past the image, 416; another path, 404; another
// method, 405. Connections are kept alive, each served in turn as its requests come. For tests,
// `cut_at_range` closes the connection halfway through the body of that range (counted from 0
// over the server's life): the link cut mid-chunk.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rig::ota {

struct ImageServerOptions {
  std::string listen = "127.0.0.1"; //!< the address to listen on
  std::uint16_t port = 0;           //!< 0: one the system picks
  std::optional<std::uint64_t> cut_at_range; //!< (tests) the range whose body is cut halfway
};

class ImageServer {
 public:
  //! Listens at once (an I/O error, 74, when it cannot) and serves `image` at `path` ("/x.rigimg").
  ImageServer(std::vector<std::uint8_t> image, std::string path, ImageServerOptions options);
  ~ImageServer();
  ImageServer(const ImageServer&) = delete;
  ImageServer& operator=(const ImageServer&) = delete;

  [[nodiscard]] std::uint16_t port() const;
  [[nodiscard]] const std::string& path() const;
  //! Body bytes written to the sockets so far (a cut one's part included).
  [[nodiscard]] std::uint64_t body_bytes() const;
  //! Range requests served so far (cut ones included).
  [[nodiscard]] std::uint64_t ranges() const;
  [[nodiscard]] std::uint64_t connections() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace rig::ota
