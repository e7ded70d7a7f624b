#pragma once
// Text-line commands from the serial monitor (thesis 5.2: typing "start" or "stop").
#include <stddef.h>
#include <stdint.h>

#include "rigfw/board_state.hpp"

namespace rigfw {

//! Collects characters into lines in fixed storage; over-long lines are dropped whole.
template <size_t N>
class LineBuffer {
 public:
  //! Feeds one character; true when a complete line is ready in line().
  bool push(char c) {
    if (c == '\n' || c == '\r') {
      if (overflow_) {
        overflow_ = false;
        size_ = 0;
        return false;
      }
      if (size_ == 0) return false;
      buf_[size_] = '\0';
      ready_ = size_;
      size_ = 0;
      return true;
    }
    if (size_ + 1 >= N) {
      overflow_ = true;
      return false;
    }
    buf_[size_++] = c;
    return false;
  }
  //! The last complete line, NUL-terminated.
  const char* line() const { return buf_; }
  size_t length() const { return ready_; }

 private:
  char buf_[N] = {};
  size_t size_ = 0;
  size_t ready_ = 0;
  bool overflow_ = false;
};

namespace detail {
constexpr bool is_space(char c) { return c == ' ' || c == '\t'; }
constexpr bool same_word(const char* begin, const char* end, const char* word) {
  for (; begin != end && *word != '\0'; ++begin, ++word)
    if (*begin != *word) return false;
  return begin == end && *word == '\0';
}
} // namespace detail

//! The event a command line names ("start", "stop", "reset"; blanks around it ignored),
//! or BoardEvent::none for anything else.
constexpr BoardEvent parse_command(const char* line) {
  const char* b = line;
  while (detail::is_space(*b)) ++b;
  const char* e = b;
  while (*e != '\0') ++e;
  while (e != b && detail::is_space(*(e - 1))) --e;
  if (detail::same_word(b, e, "start")) return BoardEvent::start;
  if (detail::same_word(b, e, "stop")) return BoardEvent::stop;
  if (detail::same_word(b, e, "reset")) return BoardEvent::reset;
  return BoardEvent::none;
}

} // namespace rigfw
