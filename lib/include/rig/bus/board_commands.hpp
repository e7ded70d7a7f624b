#pragma once
// bus-send's binary commands to the wheel-legged robot (man/man1/bus-send.1, BOARD COMMANDS):
//   ping BOARD...                pong and round trip per board
//   identity BOARD...            leg, joint, firmware version, schema hash
//   estop                        the emergency stop to every board (through the main board)
//   reset BOARD...               a board's latched fault cleared
//   param get BOARD.NAME         a parameter, by its name in the board's own list
//   param set BOARD.NAME VALUE   set (refused while the board is READY or RUNNING: estop first)
//   param save BOARD             the store written to flash
//   param list BOARD             every parameter and its value
//   stream twist [FILE]          a t, v, vn, omega table as timed body twists to the main board
//                                (mainboard/twist_stream.hpp), sent ahead of its clock by --lead
// BOARD is a name or a pattern (rig/bus/board_target.hpp).
#include <string>

#include "rig/bus/bus_send.hpp"
#include "rig/bus/transport.hpp"

namespace rig::bus {

//! One of the names above.
bool is_board_command(const std::string& command);
//! The command's arguments checked before the port is opened (usage errors, 2).
void check_board_command(const BusSendOptions& options);
//! Runs it over `link`; writes the answers (text, or JSON with --json) only when all succeeded.
//! Errors: no answer or a refusal 1, a bad table 65, the table missing 66.
int board_command(const BusSendOptions& options, Transport& link, const io::Streams& streams);

} // namespace rig::bus
