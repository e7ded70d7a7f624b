#pragma once
// bus-send as one library call (man/man1/bus-send.1): a one-shot text command or a script to a
// board on a port, and the board's lines back as text or JSON.
#include <string>
#include <vector>

#include "rig/bus/transport.hpp"
#include "rig/io/streams.hpp"

namespace rig::bus {

struct BusSendOptions {
  std::string port = "auto";  //!< -p: a path, tcp:HOST:PORT, VID:PID[:SERIAL] or auto
  SerialSettings serial;      //!< --baud, --flow, --dtr
  double timeout_s = 1;       //!< a reply's wait (and an expect's without `within`)
  int retries = 2;            //!< one-shot: a command without an answer is sent again this many times
  double quiet_s = 0.05;      //!< one-shot: the answer's lines end after this much silence
  double wait_port_s = 0;     //!< wait this long for the port to appear (a board that is booting)
  bool crc = false;           //!< --crc: lines out with their *XX suffix; lines in must carry a good one
  bool json = false;          //!< --json: the lines as a rig.bus-send/1 document
  std::string text;           //!< --text COMMAND: one command
  std::string script;         //!< script FILE, "-" for standard input
  std::string command;        //!< a board command (rig/bus/board_commands.hpp): ping, identity, estop, reset, param, stream
  std::vector<std::string> args; //!< its arguments
  double duration_s = 0;      //!< record: how long (wall clock); 0: until SIGINT or SIGTERM
  int record_every_ms = 40;   //!< record: a telemetry record this often (the main board's tick: 40 ms)
  std::string record_file;    //!< stream --record FILE: the telemetry while streaming, as record writes it
  std::string stats_file;     //!< --stats FILE: round trips per board, hop and leg bus (rig.bus-stats/1)
  double lead_s = 0.15;       //!< stream: rows go this far ahead of the main board's clock (under its 300 ms watchdog)
};

//! Runs bus-send; returns 0. Usage 2, a bad script 65 (before the port is opened), no port 66, the
//! board silent or refusing 1 (a script's failure at its file:line), a link failure 74; a run that
//! fails writes nothing on stdout.
int bus_send(const BusSendOptions& options, const io::Streams& streams);

} // namespace rig::bus
