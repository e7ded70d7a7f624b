#pragma once
// Text messages on a serial line (thesis 5.2: the board reports its state on the monitor line).
// The line never blocks a control period: what it does not take is dropped and counted.
#include <stddef.h>

#include "righal/serial.hpp"

namespace rigfw {

//! Writes NUL-terminated `text`; returns the bytes the line did not take.
inline size_t write_text(righal::Serial& serial, const char* text) {
  size_t n = 0;
  while (text[n] != '\0') ++n;
  return n - serial.write(text, n);
}

//! Writes the line "<word> <name>\n" (e.g. "state running"); returns the bytes the line did not take.
inline size_t write_message(righal::Serial& serial, const char* word, const char* name) {
  return write_text(serial, word) + write_text(serial, " ") + write_text(serial, name) + write_text(serial, "\n");
}

} // namespace rigfw
