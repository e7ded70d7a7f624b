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
//   stream [twist|joints] [FILE] a t, v, vn, omega table as timed body twists to the main board, or
//                                the legs' references (leg<l>_steer, _wheel, _theta1, _theta2)
//                                (mainboard/timed_stream.hpp), sent ahead of its clock by --lead
//   set BOARD position RAD       a spring joint's posture reference, held by the main board
//   record                       the main board's telemetry as CSV
// BOARD is a name or a pattern (rig/bus/board_target.hpp).
#include <functional>
#include <memory>
#include <string>

#include "rig/bus/bus_send.hpp"
#include "rig/bus/transport.hpp"

namespace rig::bus {

//! One of the names above.
bool is_board_command(const std::string& command);
//! A script's expect of `field` on `board` checked as far as it can be without the port: the main
//! board's fields are known (drive and its telemetry columns); a leg board's are state and its
//! parameters, which it lists itself. A usage error otherwise.
void check_expect_field(const std::string& board, const std::string& field);
//! The command's arguments checked as far as they can be without the port (usage errors, 2).
void check_board_command(const BusSendOptions& options);
//! Checks the command's arguments and reads its table (usage errors 2, a bad table 65, the table
//! missing 66), then opens the port with `open` and runs it; writes the answers (text, or JSON
//! with --json) only when all succeeded. No answer or a refusal: 1.
int board_command(const BusSendOptions& options, const std::function<std::unique_ptr<Transport>()>& open, const io::Streams& streams);

struct Script;
//! Runs a script of board commands (rig/bus/text_script.hpp): its tables read first, then each step
//! in turn; the answers and the expects' values written when all passed. A failure names the
//! script's file and line (exit 1).
int run_board_script(const Script& script, const BusSendOptions& options, const std::function<std::unique_ptr<Transport>()>& open,
                     const io::Streams& streams);

} // namespace rig::bus
