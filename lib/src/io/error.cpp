#include "rig/io/error.hpp"

#include <fmt/format.h>

namespace rig {

std::string Where::str() const {
  if (file.empty()) return {};
  if (line == 0) return file;
  if (col == 0) return fmt::format("{}:{}", file, line);
  return fmt::format("{}:{}:{}", file, line, col);
}

Error::Error(Exit code, std::string message, Where where)
    : std::runtime_error(message), code_(code), where_(std::move(where)), message_(std::move(message)) {}

std::string Error::diagnostic(std::string_view program) const {
  const std::string place = where_.str();
  if (place.empty()) return fmt::format("{}: {}", program, message_);
  return fmt::format("{}: {}: {}", program, place, message_);
}

void fail_data(std::string message, Where where) { throw Error(Exit::data, std::move(message), std::move(where)); }
void fail_usage(std::string message) { throw Error(Exit::usage, std::move(message)); }
void fail_operation(std::string message) { throw Error(Exit::failed, std::move(message)); }
void fail_io(std::string message, Where where) { throw Error(Exit::io, std::move(message), std::move(where)); }

} // namespace rig
