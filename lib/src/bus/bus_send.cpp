// bus-send's job: check the request and the script, open the port, exchange the lines, and only
// then write what the board said.
#include "rig/bus/bus_send.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <filesystem>
#include <optional>
#include <ostream>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "rig/bus/airsat_text.hpp"
#include "rig/bus/board_commands.hpp"
#include "rig/bus/port_name.hpp"
#include "rig/bus/text_script.hpp"
#include "rig/io/error.hpp"
#include "rig/io/files.hpp"
#include "rig/io/json_writer.hpp"

namespace rig::bus {

namespace {

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }
Millis millis(double s) { return Millis(static_cast<long long>(std::ceil(s * 1000))); }

// a line the board said, and after which of ours
struct Heard {
  std::size_t step_line = 0; // 0: a one-shot command
  std::string after;
  BoardLine line;
};

std::string refusal_hint(const BoardLine& line) {
  if (line.value == "missing crc") return " (the board takes only checked lines since it got one: add --crc)";
  if (line.value == "bad crc") return " (our line was corrupted on the way, or the board's check differs)";
  return "";
}

std::unique_ptr<Transport> open_waiting(const BusSendOptions& o) { return open_port_waiting(o.port, o.serial, millis(o.timeout_s), o.wait_port_s); }

// one command: sent until the board answers, then its lines until it falls quiet
void one_shot(AirsatText& link, const BusSendOptions& o, std::vector<Heard>& heard) {
  const int tries = o.retries + 1;
  std::optional<BoardLine> first;
  for (int t = 0; t < tries && !first; ++t) {
    link.send(o.text, millis(o.timeout_s));
    first = link.next_line(Clock::now() + seconds(o.timeout_s));
  }
  if (!first)
    fail_operation(fmt::format("{}: the board did not answer '{}' within {} s ({} {})", link.port(), o.text, o.timeout_s, tries,
                               tries == 1 ? "try" : "tries"));
  for (std::optional<BoardLine> line = std::move(first); line; line = link.next_line(Clock::now() + seconds(o.quiet_s))) {
    if (line->is_error()) fail_operation(fmt::format("{}: the board refused '{}': {}{}", link.port(), o.text, line->text, refusal_hint(*line)));
    heard.push_back({0, o.text, std::move(*line)});
  }
}

bool matches(const ScriptStep& s, const BoardLine& line) {
  if (line.field != s.field) return false;
  if (!s.tolerance) return line.value == s.value;
  char* end = nullptr;
  const double got = std::strtod(line.value.c_str(), &end);
  return end == line.value.c_str() + line.value.size() && !line.value.empty() && std::abs(got - std::strtod(s.value.c_str(), nullptr)) <= *s.tolerance;
}

std::string said(const std::vector<std::string>& lines) {
  if (lines.empty()) return "the board said nothing";
  std::string s = "the board said: ";
  for (std::size_t i = 0; i < lines.size(); ++i) s += (i > 0 ? ", " : "") + lines[i];
  return s;
}

void run_script(AirsatText& link, const Script& script, const BusSendOptions& o, std::vector<Heard>& heard) {
  std::string last_command;
  std::deque<Heard> unread; // heard during waits, not yet looked at by an expect
  const auto keep = [&](const Heard& h) {
    if (h.line.is_error())
      throw Error(Exit::failed, fmt::format("the board refused '{}': {}{}", h.after, h.line.text, refusal_hint(h.line)), Where{script.name, h.step_line});
    heard.push_back(h);
  };
  for (const ScriptStep& step : script.steps) {
    switch (step.kind) {
      case ScriptStep::Kind::command:
        link.send(step.command, millis(o.timeout_s));
        last_command = step.command;
        break;
      case ScriptStep::Kind::wait: {
        const auto until = Clock::now() + seconds(step.wait_s);
        while (auto line = link.next_line(until)) unread.push_back({step.line, last_command, std::move(*line)});
        break;
      }
      case ScriptStep::Kind::expect: {
        const double window = step.within_s.value_or(o.timeout_s);
        const auto until = Clock::now() + seconds(window);
        std::vector<std::string> passed;
        for (;;) {
          std::optional<Heard> h;
          if (!unread.empty()) {
            h = std::move(unread.front());
            unread.pop_front();
          } else if (auto line = link.next_line(until)) {
            h = Heard{step.line, last_command, std::move(*line)};
          }
          if (!h)
            throw Error(Exit::failed,
                        fmt::format("expect {} {}{}: not said within {} s ({})", step.field, step.value,
                                    step.tolerance ? fmt::format(" ±{}", *step.tolerance) : "", window, said(passed)),
                        Where{script.name, step.line});
          keep(*h);
          if (matches(step, h->line)) break;
          passed.push_back(h->line.text);
        }
        break;
      }
    }
  }
  // what the last waits heard and no expect looked at
  for (const auto& h : unread) keep(h);
}

void write_text(std::ostream& out, const std::vector<Heard>& heard) {
  for (const auto& h : heard) out << h.line.text << '\n';
}

void write_json_lines(std::ostream& out, const std::vector<Heard>& heard) {
  io::OrderedJson doc;
  doc["schema"] = "rig.bus-send/1";
  auto& lines = doc["lines"] = io::OrderedJson::array();
  for (const auto& h : heard) {
    io::OrderedJson j;
    if (h.step_line > 0) j["script_line"] = h.step_line;
    j["after"] = h.after;
    j["text"] = h.line.text;
    j["field"] = h.line.field;
    j["value"] = h.line.value;
    lines.push_back(std::move(j));
  }
  io::write_json(out, doc, io::JsonLayout::expanded);
}

} // namespace

int bus_send(const BusSendOptions& o, const io::Streams& streams) {
  // the request checked whole before the port is opened
  if (!o.command.empty()) {
    if (!o.text.empty()) fail_usage(fmt::format("--text and {}: name one command", o.command));
    return board_command(o, [&] { return open_waiting(o); }, streams);
  }
  if (o.text.empty() == o.script.empty())
    fail_usage("name one command: --text COMMAND (Airsat), a board command (ping, param, stream, ...) or 'script FILE'");
  if (!o.text.empty() && !is_airsat_command(o.text))
    fail_usage(fmt::format("--text: unknown command '{}' (expected start, stop, reset or state)", o.text));
  std::optional<Script> script;
  if (!o.script.empty()) {
    io::Input in(o.script, streams.in);
    script = read_script(in.stream(), in.name());
    if (script->boards) return run_board_script(*script, o, [&] { return open_waiting(o); }, streams);
  }

  auto transport = open_waiting(o);
  AirsatText link(*transport, o.crc);
  std::vector<Heard> heard;
  if (script) {
    run_script(link, *script, o, heard);
  } else {
    one_shot(link, o, heard);
  }
  if (o.json) {
    write_json_lines(streams.out, heard);
  } else {
    write_text(streams.out, heard);
  }
  streams.out.flush();
  return 0;
}

} // namespace rig::bus
