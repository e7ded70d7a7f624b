#include "rig/io/flag_checks.hpp"

#include <cctype>
#include <cerrno>
#include <limits>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace rig::io {

std::string clip_text(std::string_view text, std::size_t max) {
  if (text.size() <= max) return std::string(text);
  return fmt::format("{}... ({} characters)", text.substr(0, max), text.size());
}

std::string number_for_message(double v) {
  if (v == std::numeric_limits<double>::max()) return "the largest double";
  if (v == -std::numeric_limits<double>::max()) return "minus the largest double";
  return fmt::format("{:.6g}", v);
}

std::string parse_finite(std::string_view text, double& v) {
  const std::string s(text);
  const auto quoted = fmt::format("'{}'", clip_text(text));
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front())) != 0) return quoted + " is not a number";
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return quoted + " is not a number";
  // strtod reads "nan", "inf" and "infinity" too: none is a usable value of a flag
  if (std::isnan(v) || (std::isinf(v) && errno != ERANGE)) return quoted + " is not a finite number";
  if (errno == ERANGE && std::abs(v) > 1.0) return quoted + " is out of the range of a double";
  if (errno == ERANGE) v = 0.0 * v; // an underflow reads as a signed zero, as CLI11 will convert it
  return {};
}

std::string point_problem(std::string_view text, std::array<double, 2>& xy) {
  const auto comma = text.find(',');
  if (comma == std::string_view::npos) return "no comma";
  if (text.find(',', comma + 1) != std::string_view::npos) return "more than one comma";
  for (std::size_t k = 0; k < 2; ++k) {
    auto part = k == 0 ? text.substr(0, comma) : text.substr(comma + 1);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    if (auto why = parse_finite(part, xy[k]); !why.empty()) return why;
  }
  return {};
}

} // namespace rig::io
