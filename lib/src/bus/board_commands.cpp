// bus-send's binary commands to the wheel-legged robot's boards (rig/bus/board_commands.hpp):
// each target asked through its own LinkClient over the one port, the main board routing what is
// for a leg board; every answer gathered before the first byte of output.
#include "rig/bus/board_commands.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "rig/bus/board_target.hpp"
#include "rig/bus/link_client.hpp"
#include "rig/bus/text_script.hpp"
#include "rig/io/csv.hpp"
#include "rig/io/error.hpp"
#include "rig/io/files.hpp"
#include "rig/io/json_writer.hpp"
#include "board_clients.hpp"
#include "board_stream.hpp"
#include "payload_bytes.hpp"
#include "telemetry_log.hpp"
#include "mainboard/telemetry_record.hpp"
#include "rigfw/board_state.hpp"
#include "rigfw/param_messages.hpp"

namespace rig::bus {

namespace {

using Clock = std::chrono::steady_clock;
using rigfw::MessageId;

// what one board answered, as a text line and a JSON record
struct Answer {
  std::string text;
  io::OrderedJson json;
};

// the main board's fields an expect may ask: its drive, and telemetry columns
constexpr const char* main_fields[] = {"drive", "x", "y", "theta", "v", "vn", "omega", "v_ref", "vn_ref", "omega_ref"};

using payload::get_u16;
using payload::get_u32;
using payload::put_f32;
using payload::u16;

// a float as the shortest text that reads back as the same float
std::string number(double v) { return fmt::format("{}", static_cast<float>(v)); }

LinkOptions link_options(const BusSendOptions& o) {
  return {Millis(static_cast<long long>(std::ceil(o.timeout_s * 1000))), o.retries + 1};
}


// a parameter's index on a board, by its name in the board's own list
struct ParamInfo {
  std::uint16_t index = 0;
  bool read_only = false;
};
std::vector<std::pair<std::string, ParamInfo>> param_list(LinkClient& c, const BoardTarget& t) {
  std::vector<std::pair<std::string, ParamInfo>> all;
  for (std::uint16_t k = 0, count = 1; k < count; ++k) {
    const LinkReply r = c.call(MessageId::param_list, u16(k), fmt::format("param list {}", t.name));
    if (r.id != MessageId::param_info || r.payload.size() < 5) throw Error(Exit::failed, fmt::format("param list {}: not a param_info answer", t.name));
    count = get_u16(r.payload, 2);
    all.push_back({std::string(r.payload.begin() + 5, r.payload.end()), {get_u16(r.payload, 0), (r.payload[4] & rigfw::param_type_read_only) != 0}});
  }
  return all;
}
ParamInfo find_param(LinkClient& c, const BoardTarget& t, const std::string& name) {
  std::string names;
  for (const auto& [n, info] : param_list(c, t)) {
    if (n == name) return info;
    names += (names.empty() ? "" : ", ") + n;
  }
  throw Error(Exit::usage, fmt::format("{} has no parameter '{}' (it has {})", t.name, name, names));
}
float param_value(LinkClient& c, const BoardTarget& t, std::uint16_t index, const std::string& what) {
  const LinkReply r = c.call(MessageId::param_get, u16(index), what);
  if (r.id != MessageId::param_value || r.payload.size() != rigfw::param_value_bytes) throw Error(Exit::failed, fmt::format("{}: not a param_value answer", what));
  (void)t;
  return rigfw::bits_float(get_u32(r.payload, 3));
}

Answer param_answer(const std::string& board, const std::string& name, float value, const char* verb) {
  Answer a{fmt::format("{}.{} {}{}", board, name, number(value), verb[0] ? fmt::format(" ({})", verb) : ""), {}};
  a.json = {{"board", board}, {"parameter", name}, {"value", value}};
  if (verb[0]) a.json["done"] = verb;
  return a;
}

void require_args(const BusSendOptions& o, std::size_t least, std::size_t most, const char* usage) {
  if (o.args.size() < least || o.args.size() > most) fail_usage(fmt::format("{}: expected {}", o.command, usage));
}

std::vector<BoardTarget> all_targets(const std::vector<std::string>& patterns) {
  std::vector<BoardTarget> out;
  for (const auto& p : patterns)
    for (auto& t : board_targets(p)) out.push_back(std::move(t));
  return out;
}

// the stream's line, and its report of late rows
Answer stream_answer(const std::string& kind, const StreamOutcome& r, std::ostream& err) {
  if (r.late > 0)
    err << fmt::format("bus-send: {} of {} rows reached the main board after their time: the host or the link fell behind "
                       "(the board held the last row's values meanwhile)\n",
                       r.late, r.rows);
  Answer a{fmt::format("main stream {} {} rows {} s late {}", kind, r.rows, number(r.duration_s), r.late), {}};
  a.json = {{"board", "main"}, {"stream", kind}, {"rows", r.rows}, {"duration_s", r.duration_s}, {"late_rows", r.late}};
  return a;
}

// ---- telemetry ----

volatile std::sig_atomic_t interrupted = 0;
extern "C" void on_interrupt(int) { interrupted = 1; }

// SIGINT and SIGTERM end a recording at its next read, the log whole
struct InterruptScope {
  using Handler = void (*)(int);
  Handler old_int, old_term;
  InterruptScope() : old_int(std::signal(SIGINT, on_interrupt)), old_term(std::signal(SIGTERM, on_interrupt)) { interrupted = 0; }
  ~InterruptScope() {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

// the main board's records to `log` from now on
// the main board's records every `ms` to `handler` (0 and no handler: none any more)
void telemetry_rate(LinkClient& main, std::uint16_t ms, std::function<void(const rigfw::FrameHeader&, const std::uint8_t*)> handler) {
  if (handler) main.on_unasked(std::move(handler));
  (void)main.call(MessageId::telemetry_rate, u16(ms), fmt::format("telemetry_rate {}", ms));
  if (ms == 0) main.on_unasked(nullptr);
}

void start_telemetry(LinkClient& main, TelemetryLog& log, int every_ms) {
  telemetry_rate(main, static_cast<std::uint16_t>(every_ms), [&log](const rigfw::FrameHeader& h, const std::uint8_t* p) { log.frame(h, p); });
}
void stop_telemetry(LinkClient& main, TelemetryLog& log, std::ostream& err) {
  telemetry_rate(main, 0, nullptr);
  log.finish();
  err << fmt::format("bus-send: {} telemetry records{}\n", log.rows(), log.missed() > 0 ? fmt::format(", {} lost on the link", log.missed()) : "");
}

void record(Boards& boards, const BusSendOptions& o, const io::Streams& streams) {
  const InterruptScope scope;
  LinkClient& main = boards.main();
  TelemetryLog log(streams.out, true);
  start_telemetry(main, log, o.record_every_ms);
  const auto end = o.duration_s > 0 ? Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.duration_s))
                                    : Clock::time_point::max();
  // in slices, so a signal ends it within 100 ms, the watchdog fed meanwhile
  while (interrupted == 0 && Clock::now() < end)
    boards.wait(std::min<Clock::duration>(std::chrono::milliseconds(100), end - Clock::now()));
  stop_telemetry(main, log, streams.err);
}

} // namespace

void check_expect_field(const std::string& board, const std::string& field) {
  if (board_targets(board).front().address != rigfw::main_board_address) return; // state, or a parameter the board lists
  for (const char* f : main_fields)
    if (field == f) return;
  fail_usage(fmt::format("expect main {}: the main board has drive, x, y, theta, v, vn, omega, v_ref, vn_ref and omega_ref", field));
}

bool is_board_command(const std::string& command) {
  for (const char* c : {"ping", "identity", "estop", "reset", "param", "stream", "record", "set"})
    if (command == c) return true;
  return false;
}

// a finite number, or a usage error naming `what`
double finite_number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || text.empty() || !std::isfinite(v)) fail_usage(fmt::format("{}: '{}' is not a finite number", what, text));
  return v;
}

bool names_stream_kind(const BusSendOptions& o) { return !o.args.empty() && (o.args[0] == "twist" || o.args[0] == "joints"); }

void check_board_command(const BusSendOptions& o) {
  if (o.command != "stream" && !o.record_file.empty()) fail_usage("--record: only with stream");
  if (o.command == "estop" || o.command == "record") {
    require_args(o, 0, 0, "no arguments");
  } else if (o.command == "ping" || o.command == "identity" || o.command == "reset") {
    require_args(o, 1, 64, "BOARD... (main, leg2.joint1, 'leg*.joint0')");
    (void)all_targets(o.args);
  } else if (o.command == "stream") {
    require_args(o, 0, 2, "[twist|joints] [FILE] (- or none for stdin)");
    if (o.args.size() == 2 && !names_stream_kind(o)) fail_usage(fmt::format("stream {}: expected twist or joints before the file", o.args[0]));
  } else if (o.command == "set") {
    require_args(o, 3, 3, "BOARD position RAD (a spring joint: leg<l>.joint1 or joint2)");
    if (o.args[1] != "position") fail_usage(fmt::format("set: '{}': expected position", o.args[1]));
    for (const auto& t : board_targets(o.args[0]))
      if (rigfw::node_of(t.address) != 1 && rigfw::node_of(t.address) != 2)
        fail_usage(fmt::format("set {}: only a spring joint (joint1, joint2) takes a position; the hips steer by the robot's twist", t.name));
    (void)finite_number(o.args[2], "set");
  } else if (o.command == "param") {
    require_args(o, 2, 3, "get BOARD.NAME, set BOARD.NAME VALUE, save BOARD or list BOARD");
    const std::string& verb = o.args[0];
    if (verb != "get" && verb != "set" && verb != "save" && verb != "list") fail_usage(fmt::format("param {}: expected get, set, save or list", verb));
    if (verb == "set" && o.args.size() != 3) fail_usage("param set: expected BOARD.NAME VALUE");
    if (verb != "set" && o.args.size() != 2) fail_usage(fmt::format("param {}: expected one BOARD{}", verb, verb == "get" ? ".NAME" : ""));
    if (verb == "get" || verb == "set") (void)parameter_targets(o.args[1]);
    else (void)board_targets(o.args[1]);
    if (verb == "set") (void)finite_number(o.args[2], "param set");
  }
}

// the table a stream command names ([twist|joints] [FILE]): a file read whole, a live input's header
std::unique_ptr<StreamSource> stream_source(const BusSendOptions& o, std::istream& in) {
  const bool named = names_stream_kind(o);
  const std::string file = named ? (o.args.size() > 1 ? o.args[1] : "-") : (o.args.empty() ? "-" : o.args[0]);
  return std::make_unique<StreamSource>(named ? o.args[0] : "", file, in, 50'000);
}

// the main board's next telemetry record, asked for and stopped again
mainboard::TelemetryRecord telemetry_now(LinkClient& main, Millis timeout) {
  std::optional<mainboard::TelemetryRecord> got;
  telemetry_rate(main, 40, [&got](const rigfw::FrameHeader& h, const std::uint8_t* p) {
    mainboard::TelemetryRecord r;
    if (h.msg_id == static_cast<std::uint8_t>(MessageId::telemetry) && mainboard::get_telemetry(p, h.len, r)) got = r;
  });
  for (const auto until = Clock::now() + timeout; !got && Clock::now() < until;) main.listen(Millis(10));
  telemetry_rate(main, 0, nullptr);
  if (!got) throw Error(Exit::failed, fmt::format("no telemetry from the main board within {} ms", timeout.count()));
  return *got;
}

// one command's answers (record writes its own and answers nothing)
std::vector<Answer> execute(const BusSendOptions& o, Boards& boards, StreamSource* table, const io::Streams& streams) {
  std::vector<Answer> answers;
  if (o.command == "ping") {
    for (const auto& t : all_targets(o.args)) {
      const auto start = Clock::now();
      const std::vector<std::uint8_t> stamp{0x72, 0x69, 0x67, 0x21};
      const LinkReply r = boards[t].call(MessageId::ping, stamp, "ping " + t.name);
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      if (r.id != MessageId::pong || r.payload != stamp) throw Error(Exit::failed, fmt::format("ping {}: the pong did not echo the ping", t.name));
      answers.push_back({fmt::format("{} pong {:.3f} ms", t.name, ms), {{"board", t.name}, {"pong_ms", ms}}});
    }
  } else if (o.command == "identity") {
    for (const auto& t : all_targets(o.args)) {
      const LinkReply r = boards[t].call(MessageId::identity_get, {}, "identity " + t.name);
      if (r.id != MessageId::identity || r.payload.size() != rigfw::identity_bytes) throw Error(Exit::failed, fmt::format("identity {}: not an identity answer", t.name));
      const std::string fw = fmt::format("{}.{}.{}", r.payload[2], r.payload[3], r.payload[4]);
      const bool leg = r.payload[0] != 255;
      answers.push_back({fmt::format("{} {} firmware {} schema {:#010x}", t.name, leg ? fmt::format("leg {} joint {}", r.payload[0], r.payload[1]) : "main board", fw,
                                     get_u32(r.payload, 5)),
                         {{"board", t.name}, {"firmware", fw}, {"schema_hash", get_u32(r.payload, 5)}}});
      if (leg) answers.back().json["leg"] = r.payload[0], answers.back().json["joint"] = r.payload[1];
    }
  } else if (o.command == "estop") {
    // the broadcast: the main board stops its app and every leg bus ahead of its schedule
    LinkClient& main = boards.main();
    (void)main.call(MessageId::emergency_stop, {}, "estop");
    answers.push_back({"estop sent: the robot and every leg board stopped", {{"board", "main"}, {"estop", true}}});
  } else if (o.command == "reset") {
    for (const auto& t : all_targets(o.args)) {
      (void)boards[t].call(MessageId::reset, {}, "reset " + t.name);
      answers.push_back({fmt::format("{} reset", t.name), {{"board", t.name}, {"reset", true}}});
    }
  } else if (o.command == "param") {
    const std::string& verb = o.args[0];
    if (verb == "get" || verb == "set") {
      const auto [targets, name] = parameter_targets(o.args[1]);
      for (const auto& t : targets) {
        LinkClient& c = boards[t];
        const ParamInfo p = find_param(c, t, name);
        const std::string what = fmt::format("param {} {}.{}", verb, t.name, name);
        if (verb == "set") {
          if (p.read_only) throw Error(Exit::failed, fmt::format("{}: read-only", what));
          std::vector<std::uint8_t> payload = u16(p.index);
          put_f32(payload, std::strtod(o.args[2].c_str(), nullptr));
          (void)c.call(MessageId::param_set, payload, what);
        }
        answers.push_back(param_answer(t.name, name, param_value(c, t, p.index, what), verb == "set" ? "set" : ""));
      }
    } else if (verb == "list") {
      for (const auto& t : board_targets(o.args[1]))
        for (const auto& [name, p] : param_list(boards[t], t)) {
          answers.push_back(param_answer(t.name, name, param_value(boards[t], t, p.index, "param list " + t.name), ""));
          answers.back().json["read_only"] = p.read_only;
        }
    } else {
      for (const auto& t : board_targets(o.args[1])) {
        (void)boards[t].call(MessageId::param_save, {}, "param save " + t.name);
        answers.push_back({fmt::format("{} saved", t.name), {{"board", t.name}, {"saved", true}}});
      }
    }
  } else if (o.command == "stream") {
    LinkClient& main = boards.main();
    const std::string kind = table->joints() ? "joints" : "twist";
    if (o.record_file.empty()) {
      answers.push_back(stream_answer(kind, play_stream(main, *table, o.lead_s), streams.err));
    } else {
      io::Output out(o.record_file, streams.out);
      TelemetryLog log(out.stream(), false);
      start_telemetry(main, log, o.record_every_ms);
      answers.push_back(stream_answer(kind, play_stream(main, *table, o.lead_s), streams.err));
      stop_telemetry(main, log, streams.err);
      out.commit();
    }
  } else if (o.command == "set") {
    // the main board holds the joint there: the leg's schedule carries it
    LinkClient& main = boards.main();
    for (const auto& t : board_targets(o.args[0])) {
      const double theta = std::strtod(o.args[2].c_str(), nullptr);
      std::vector<std::uint8_t> p{static_cast<std::uint8_t>(rigfw::bus_of(t.address) - rigfw::leg_bus_first), rigfw::node_of(t.address)};
      put_f32(p, theta);
      (void)main.call(MessageId::joint_position, p, fmt::format("set {} position", t.name));
      answers.push_back({fmt::format("{} position {}", t.name, number(theta)), {{"board", t.name}, {"position_rad", theta}}});
    }
  } else if (o.command == "record") {
    record(boards, o, streams);
  }
  return answers;
}

void write_stats(const BusSendOptions& o, const Boards& boards, const io::Streams& streams) {
  if (o.stats_file.empty()) return;
  io::Output stats(o.stats_file, streams.out);
  boards.write_stats(stats.stream());
  stats.commit();
}

void write_answers(const BusSendOptions& o, const std::string& command, std::vector<Answer>& answers, const io::Streams& streams) {
  if (o.json) {
    io::OrderedJson doc;
    doc["schema"] = "rig.bus-send/1";
    doc["command"] = command;
    auto& list = doc["answers"] = io::OrderedJson::array();
    for (auto& a : answers) list.push_back(std::move(a.json));
    io::write_json(streams.out, doc, io::JsonLayout::expanded);
  } else {
    for (const auto& a : answers) streams.out << a.text << '\n';
  }
  streams.out.flush();
}

// expect's value now: the main board's drive or a telemetry column, a leg board's state, or a parameter
std::string observe(Boards& boards, const BoardTarget& t, const std::string& field, Millis timeout) {
  const bool main = t.address == rigfw::main_board_address;
  if (field == "state" || main) {
    const mainboard::TelemetryRecord r = telemetry_now(boards.main(), timeout);
    if (!main) {
      const auto& leg = r.leg[rigfw::bus_of(t.address) - rigfw::leg_bus_first];
      return rigfw::state_name(static_cast<rigfw::BoardState>(leg.state[rigfw::node_of(t.address)]));
    }
    constexpr const char* drives[] = {"stop", "path", "twist", "pose", "joints"};
    if (field == "drive") return r.drive < 5 ? drives[r.drive] : fmt::format("{}", r.drive);
    const float values[] = {r.pose[0], r.pose[1], r.pose[2], r.twist[0], r.twist[1], r.twist[2], r.twist_ref[0], r.twist_ref[1], r.twist_ref[2]};
    for (std::size_t k = 1; k < std::size(main_fields); ++k)
      if (field == main_fields[k]) return number(values[k - 1]);
  }
  LinkClient& c = boards[t];
  const ParamInfo p = find_param(c, t, field);
  return number(param_value(c, t, p.index, fmt::format("expect {} {}", t.name, field)));
}

bool matches(const ScriptStep& s, const std::string& got) {
  if (!s.tolerance) return got == s.value;
  char* end = nullptr;
  const double v = std::strtod(got.c_str(), &end);
  return end == got.c_str() + got.size() && !got.empty() && std::abs(v - std::strtod(s.value.c_str(), nullptr)) <= *s.tolerance;
}

int board_command(const BusSendOptions& o, const std::function<std::unique_ptr<Transport>()>& open, const io::Streams& streams) {
  check_board_command(o);
  // a table streamed is read whole and checked before the port is opened
  std::unique_ptr<StreamSource> table;
  if (o.command == "stream") table = stream_source(o, streams.in);
  const std::unique_ptr<Transport> link = open();
  Boards boards(*link, link_options(o));
  std::vector<Answer> answers = execute(o, boards, table.get(), streams);
  write_stats(o, boards, streams);
  if (o.command != "record") write_answers(o, o.command, answers, streams);
  return 0;
}

int run_board_script(const Script& script, const BusSendOptions& o, const std::function<std::unique_ptr<Transport>()>& open,
                     const io::Streams& streams) {
  // every table the script streams, read and checked before the port is opened
  std::map<std::size_t, std::unique_ptr<StreamSource>> tables;
  for (const ScriptStep& s : script.steps) {
    if (s.command != "stream") continue;
    BusSendOptions step = o;
    step.command = s.command;
    step.args = s.args;
    try {
      tables.emplace(s.line, stream_source(step, streams.in));
    } catch (const Error& e) {
      throw Error(e.code(), fmt::format("{} (the stream at line {})", e.what(), s.line), Where{script.name, s.line});
    }
  }
  const std::unique_ptr<Transport> link = open();
  Boards boards(*link, link_options(o));
  std::vector<Answer> answers;
  const Millis timeout(static_cast<long long>(std::ceil(o.timeout_s * 1000)));
  for (const ScriptStep& s : script.steps) {
    try {
      if (s.kind == ScriptStep::Kind::command) {
        BusSendOptions step = o;
        step.command = s.command;
        step.args = s.args;
        const auto it = tables.find(s.line);
        for (auto& a : execute(step, boards, it == tables.end() ? nullptr : it->second.get(), streams)) answers.push_back(std::move(a));
      } else if (s.kind == ScriptStep::Kind::wait) {
        boards.wait(std::chrono::duration<double>(s.wait_s));
      } else {
        const BoardTarget t = board_targets(s.board).front();
        const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.within_s.value_or(o.timeout_s)));
        std::string got;
        for (;;) {
          got = observe(boards, t, s.field, timeout);
          if (matches(s, got) || Clock::now() >= until) break;
          boards.wait(std::chrono::milliseconds(50));
        }
        if (!matches(s, got))
          throw Error(Exit::failed, fmt::format("expect {} {} {}{}: {} within {} s", s.board, s.field, s.value,
                                                s.tolerance ? fmt::format(" ±{}", *s.tolerance) : "", got, s.within_s.value_or(o.timeout_s)));
        answers.push_back({fmt::format("{} {} {}", t.name, s.field, got), {{"board", t.name}, {"field", s.field}, {"value", got}}});
        answers.back().json["script_line"] = s.line;
      }
    } catch (const Error& e) {
      if (!e.where().file.empty()) throw;
      throw Error(e.code(), e.what(), Where{script.name, s.line});
    }
  }
  write_stats(o, boards, streams);
  write_answers(o, "script", answers, streams);
  return 0;
}

} // namespace rig::bus
