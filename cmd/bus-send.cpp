// bus-send: commands and scripts to a board over serial or TCP (man bus-send). Thin main: the
// flags become rig::bus::BusSendOptions, then one library call.
#include <iostream>
#include <limits>
#include <string>

#include "rig/bus/bus_send.hpp"
#include "rig/cli/program.hpp"
#include "rig/cli/validators.hpp"

int main(int argc, char** argv) {
  return rig::cli::run_program("bus-send", [&] {
    CLI::App app{"bus-send: commands, scripts and streams to a board over a tty, a pty or TCP"};
    app.footer(R"(examples:
  bus-send -p /dev/ttyACM0 --text start             start the Airsat board, print its answer
  bus-send -p 16c0:0483 --text state --json         ask the board on that USB id for its state
  bus-send -p board --crc script run.txt            a script, every line checked by CRC-8
  printf 'start\nexpect state running within 5\n' | bus-send -p tcp:127.0.0.1:5000 script -
  bus-send -p robot ping main leg2.joint1            the wheel-legged robot's boards (sim-run wheel-leg --serve robot)
  bus-send -p robot param get 'leg*.joint0.kp'       a parameter of every hip board
  bus-send -p robot estop; bus-send -p robot param set leg0.joint1.k_integral -900
  bus-send -p robot stream twist twists.csv          t, v, vn, omega rows driven at their t by the main board
  kin-solve twists.csv | bus-send -p robot stream joints   each leg's steer and wheel, as given
  bus-send -p robot set 'leg*.joint1' position 0.1   the upper joints' posture reference
  bus-send -p robot record --duration 30 > telemetry.csv   the main board's telemetry, ready for log-plot
exit status: 0 ok, 1 the board did not answer or refused (a script's expect failed), 2 usage,
65 bad script or table, 66 no such port or file, 74 I/O error)");
    app.fallthrough();
    app.require_subcommand(0, 1);
    rig::bus::BusSendOptions o;
    std::string flow = "none", dtr;
    app.add_option("-p,--port", o.port, "the board's port: a path, tcp:HOST:PORT, VID:PID[:SERIAL] or auto (the one USB serial board)")
        ->capture_default_str();
    app.add_option("--text", o.text, "one Airsat text command: start, stop, reset or state")
        ->check(rig::cli::one_of({"start", "stop", "reset", "state"}));
    app.add_flag("--json", o.json, "the board's lines as a JSON document (rig.bus-send/1)");
    app.add_flag("--crc", o.crc, "lines out with their *XX CRC-8 suffix; a line in without a good one is an error");
    app.add_option("--timeout", o.timeout_s, "seconds to wait for an answer (and an expect without 'within')")
        ->check(rig::cli::number_between(0.001, 3600))->capture_default_str();
    app.add_option("--retries", o.retries, "a one-shot command without an answer is sent again N times")
        ->check(rig::cli::integer_between(0, 100))->capture_default_str();
    app.add_option("--quiet", o.quiet_s, "a one-shot answer's lines end after this many seconds of silence")
        ->check(rig::cli::number_between(0.001, 60))->capture_default_str();
    app.add_option("--wait-port", o.wait_port_s, "wait up to S seconds for the port to appear (a board booting)")
        ->check(rig::cli::number_between(0, 3600))->capture_default_str();
    app.add_option("--baud", o.serial.baud, "a tty's baud rate (8N1)")
        ->check(rig::cli::integer_between(50, 4000000))->capture_default_str();
    app.add_option("--flow", flow, "a tty's flow control: none, hardware or software")
        ->check(rig::cli::one_of({"none", "hardware", "software"}))->capture_default_str();
    app.add_option("--dtr", dtr, "set a tty's DTR on or off (default: left as it is; dropping it resets many boards)")
        ->check(rig::cli::one_of({"on", "off"}));
    app.add_option("--stats", o.stats_file, "board commands: round-trip times per board, hop and leg bus (p50, p90, p99, max, histogram) as JSON to FILE")
        ->type_name("FILE");
    app.add_option("--lead", o.lead_s, "stream: send rows this many seconds ahead of the main board's clock")
        ->check(rig::cli::number_between(0.01, 0.25))->capture_default_str();
    // the wheel-legged robot's boards (rig/bus/board_commands.hpp)
    const auto board = [&](const char* name, const char* what, const char* args_help, bool needs_args) {
      auto* sub = app.add_subcommand(name, what);
      auto* a = sub->add_option("args", o.args, args_help);
      if (needs_args) a->required();
      sub->callback([&o, name] { o.command = name; });
      return sub;
    };
    board("ping", "ping boards of the wheel-legged robot: main, leg<l>.joint<j>, or a pattern ('leg*.joint0')", "BOARD...", true);
    board("identity", "each board's leg, joint, firmware version and schema hash", "BOARD...", true);
    board("estop", "the emergency stop: every board's motors off at its next tick", "", false);
    board("reset", "clear a board's latched fault (the robot stays stopped)", "BOARD...", true);
    board("param", "a board's parameters: get BOARD.NAME, set BOARD.NAME VALUE, save BOARD, list BOARD", "get|set|save|list ARGS", true);
    auto* stream = board("stream", "stream [twist|joints] [FILE]: a table as timed body twists (t, v, vn, omega) or legs' references (leg<l>_steer, _wheel, _theta1, _theta2) to the main board", "[twist|joints] [FILE]", false);
    board("set", "set BOARD position RAD: the main board holds a spring joint (leg<l>.joint1, joint2) there", "BOARD position RAD", true);
    stream->add_option("--record", o.record_file, "the main board's telemetry while streaming, as record writes it, to FILE")->type_name("FILE");
    auto* record = board("record", "the main board's telemetry as CSV on stdout (t, host_t, x, y, theta, v, ..., leg<l>_steer, ...)", "", false);
    record->add_option("--duration", o.duration_s, "seconds to record (default: until interrupted)")->check(rig::cli::number_between(0.001, 1e6));
    for (auto* sub : {stream, record})
      sub->add_option("--every", o.record_every_ms, "a telemetry record every MS milliseconds")->check(rig::cli::integer_between(40, 60000))->capture_default_str();
    auto* script = app.add_subcommand("script", "run a script: one step a line: Airsat's (start, stop, reset, state, wait S, expect FIELD VALUE [±TOL] [within S]) or board commands (ping ..., param ..., wait S, expect BOARD FIELD VALUE [±TOL] [within S])");
    script->add_option("file", o.script, "the script; - for standard input")->required();
    rig::cli::parse(app, argc, argv);

    if (flow == "hardware") o.serial.flow = rig::bus::SerialSettings::Flow::hardware;
    if (flow == "software") o.serial.flow = rig::bus::SerialSettings::Flow::software;
    if (!dtr.empty()) o.serial.dtr = dtr == "on";
    const rig::io::Streams streams{std::cin, std::cout, std::cerr, rig::io::Provenance::of("bus-send", argc, argv)};
    return rig::bus::bus_send(o, streams);
  });
}
