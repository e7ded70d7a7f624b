// Serial command lines (thesis 5.2: "start" and "stop" typed in the serial monitor).
#include <doctest/doctest.h>

#include <string>

#include "rigfw/command_line.hpp"

using rigfw::BoardEvent;

TEST_CASE("commands are whole words, blanks around them ignored") {
  CHECK(rigfw::parse_command("start") == BoardEvent::start);
  CHECK(rigfw::parse_command("  stop\t") == BoardEvent::stop);
  CHECK(rigfw::parse_command("reset") == BoardEvent::reset);
  CHECK(rigfw::parse_command("starter") == BoardEvent::none);
  CHECK(rigfw::parse_command("sta") == BoardEvent::none);
  CHECK(rigfw::parse_command("") == BoardEvent::none);
  CHECK(rigfw::parse_command("STOP") == BoardEvent::none);
}

TEST_CASE("lines split at LF or CR LF; over-long lines are dropped whole") {
  rigfw::LineBuffer<8> b;
  std::string got;
  for (char c : std::string("start\r\nstop\n\nabcdefghijk\nreset\n"))
    if (b.push(c)) got += std::string(b.line()) + "|";
  CHECK(got == "start|stop|reset|");
}
