#pragma once
// bus-send's scripts (man/man1/bus-send.1, SCRIPTS): one step a line, `#` to the end of a line
// a comment, blank lines ignored. A script for a text-line board (Airsat):
//   start | stop | reset | state          a command line, sent as it stands
//   wait S                                 listen for S seconds
//   expect FIELD VALUE [±TOL] [within S]   the board says "FIELD VALUE" (VALUE a number within
//                                          TOL when TOL is given) within S seconds (default: the
//                                          one-shot timeout); the lines before it are passed over
// or, when one of its lines is a board command of the wheel-legged robot (rig/bus/board_commands.hpp:
// ping, identity, estop, reset BOARD..., param, set, stream), a script of board commands:
//   COMMAND ARGS...                        a board command, as on bus-send's command line
//   wait S                                 S seconds, keep-alives going
//   expect BOARD FIELD VALUE [±TOL] [within S]   the board's FIELD (a parameter's name, or state,
//                                          or the main board's drive or a telemetry column) is
//                                          VALUE, asked again until S seconds have passed
#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace rig::bus {

struct ScriptStep {
  enum class Kind { command, wait, expect };
  Kind kind = Kind::command;
  std::size_t line = 0;         //!< its line in the script, from 1
  std::string text;             //!< the step as written, comment and blanks removed
  std::string command;          //!< a command's line, or a board command's name
  std::vector<std::string> args; //!< a board command's arguments
  std::string board;            //!< a board script's expect: the board asked
  double wait_s = 0;            //!< wait S
  std::string field, value;     //!< expect FIELD VALUE
  std::optional<double> tolerance;
  std::optional<double> within_s;
};

struct Script {
  std::string name; //!< the file's name, "-" for standard input
  bool boards = false; //!< a script of board commands
  std::vector<ScriptStep> steps;
};

//! Reads a whole script; a bad line is a data error (65) at its file:line:col naming what was
//! expected there.
Script read_script(std::istream& in, const std::string& name);

} // namespace rig::bus
