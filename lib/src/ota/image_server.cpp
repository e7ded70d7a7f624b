// ota-push's image server (rig/ota/image_server.hpp): Beast parses each request; the response's
// head is written by hand, then the part of the image asked for, from the image in memory.
#include "rig/ota/image_server.hpp"

#include <charconv>
#include <chrono>
#include <string_view>
#include <thread>
#include <utility>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <fmt/format.h>

#include "rig/io/error.hpp"

namespace rig::ota {

namespace asio = boost::asio;
namespace http = boost::beast::http;
using tcp = asio::ip::tcp;

namespace {

std::string_view view(boost::beast::string_view s) { return {s.data(), s.size()}; }

// "bytes=FROM-TO" or "bytes=FROM-" of an image of `size` bytes; false when it is not one range
bool parse_range(std::string_view text, std::uint64_t size, std::uint64_t& from, std::uint64_t& to) {
  if (text.rfind("bytes=", 0) != 0) return false;
  text.remove_prefix(6);
  const auto dash = text.find('-');
  if (dash == std::string_view::npos || text.find(',') != std::string_view::npos) return false;
  const auto first = text.substr(0, dash), last = text.substr(dash + 1);
  if (first.empty() || std::from_chars(first.data(), first.data() + first.size(), from).ec != std::errc{}) return false;
  if (last.empty()) to = size == 0 ? 0 : size - 1;
  else if (std::from_chars(last.data(), last.data() + last.size(), to).ec != std::errc{}) return false;
  if (to >= size) to = size - 1;
  return true;
}

} // namespace

struct ImageServer::Impl {
  std::vector<std::uint8_t> image;
  std::string path;
  ImageServerOptions options;
  asio::io_context io;
  tcp::acceptor acceptor{io};
  asio::steady_timer retry{io};
  std::thread thread;
  std::uint16_t port = 0;
  std::atomic<std::uint64_t> body_bytes{0}, ranges{0}, connections{0};

  struct Connection : std::enable_shared_from_this<Connection> {
    Impl& server;
    tcp::socket socket;
    boost::beast::flat_buffer buffer;
    http::request<http::empty_body> request;
    std::string head;
    std::size_t from = 0, length = 0;
    bool cut = false;
    Connection(Impl& s, tcp::socket sock) : server(s), socket(std::move(sock)) {}

    void read() {
      request = {};
      http::async_read(socket, buffer, request, [self = shared_from_this()](boost::beast::error_code ec, std::size_t) {
        if (!ec) self->answer();
      });
    }

    void answer() {
      const std::uint64_t size = server.image.size();
      from = length = 0;
      cut = false;
      int status = 200;
      std::string extra;
      if (request.method() != http::verb::get && request.method() != http::verb::head) {
        status = 405;
      } else if (view(request.target()) != server.path) {
        status = 404;
      } else if (const auto range = request.find(http::field::range); range != request.end()) {
        std::uint64_t a = 0, b = 0;
        if (!parse_range(view(range->value()), size, a, b) || a >= size || b < a) {
          status = 416;
          extra = fmt::format("Content-Range: bytes */{}\r\n", size);
        } else {
          status = 206;
          from = a;
          length = b - a + 1;
          extra = fmt::format("Content-Range: bytes {}-{}/{}\r\n", a, b, size);
          const std::uint64_t n = server.ranges++;
          cut = server.options.cut_at_range && *server.options.cut_at_range == n;
        }
      } else {
        length = size;
      }
      const char* reason = status == 200 ? "OK" : status == 206 ? "Partial Content" : status == 404 ? "Not Found" : status == 405 ? "Method Not Allowed" : "Range Not Satisfiable";
      if (request.method() == http::verb::head) length = 0;
      head = fmt::format("HTTP/1.1 {} {}\r\nServer: ota-push\r\nContent-Type: application/octet-stream\r\nAccept-Ranges: bytes\r\n{}Content-Length: {}\r\n\r\n",
                         status, reason, extra, length);
      // the cut: half the body, then the connection closed
      const std::size_t sent = cut ? length / 2 : length;
      // counted as it is handed to the socket: a reader may have the bytes before the write's end
      server.body_bytes += sent;
      std::vector<asio::const_buffer> out{asio::buffer(head), asio::buffer(server.image.data() + from, sent)};
      asio::async_write(socket, out, [self = shared_from_this()](boost::beast::error_code ec, std::size_t) {
        if (ec) return;
        if (self->cut || !self->request.keep_alive()) {
          boost::beast::error_code ignored;
          self->socket.shutdown(tcp::socket::shutdown_both, ignored);
          self->socket.close(ignored);
          return;
        }
        self->read();
      });
    }
  };

  void accept() {
    acceptor.async_accept([this](boost::beast::error_code ec, tcp::socket s) {
      // the server closing ends it; any other error (an aborted connection, no descriptor) only
      // that one connection
      if (ec == asio::error::operation_aborted || !acceptor.is_open()) return;
      if (ec) {
        // out of descriptors, say: try again shortly, not at once
        retry.expires_after(std::chrono::milliseconds(50));
        retry.async_wait([this](boost::beast::error_code e) {
          if (!e) accept();
        });
        return;
      }
      ++connections;
      boost::beast::error_code ignored;
      s.set_option(tcp::no_delay(true), ignored);
      std::make_shared<Connection>(*this, std::move(s))->read();
      accept();
    });
  }
};

ImageServer::ImageServer(std::vector<std::uint8_t> image, std::string path, ImageServerOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->image = std::move(image);
  impl_->path = std::move(path);
  impl_->options = std::move(options);
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(impl_->options.listen, ec);
  if (ec) fail_usage(fmt::format("--http-listen {}: not an IP address", impl_->options.listen));
  const tcp::endpoint at(address, impl_->options.port);
  impl_->acceptor.open(at.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(at, ec);
  if (!ec) impl_->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) fail_io(fmt::format("the image server cannot listen on {}:{}: {}", impl_->options.listen, impl_->options.port, ec.message()));
  impl_->port = impl_->acceptor.local_endpoint().port();
  impl_->accept();
  impl_->thread = std::thread([this] { impl_->io.run(); });
}

ImageServer::~ImageServer() {
  impl_->io.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

std::uint16_t ImageServer::port() const { return impl_->port; }
const std::string& ImageServer::path() const { return impl_->path; }
std::uint64_t ImageServer::body_bytes() const { return impl_->body_bytes; }
std::uint64_t ImageServer::ranges() const { return impl_->ranges; }
std::uint64_t ImageServer::connections() const { return impl_->connections; }

} // namespace rig::ota
