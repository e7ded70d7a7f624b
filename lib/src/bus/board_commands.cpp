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
#include "rig/io/csv.hpp"
#include "rig/io/error.hpp"
#include "rig/io/files.hpp"
#include "rig/io/json_writer.hpp"
#include "telemetry_log.hpp"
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

std::vector<std::uint8_t> u16(std::uint16_t v) { return {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8)}; }
std::uint16_t get_u16(const std::vector<std::uint8_t>& p, std::size_t at) { return static_cast<std::uint16_t>(p.at(at) | p.at(at + 1) << 8); }
std::uint32_t get_u32(const std::vector<std::uint8_t>& p, std::size_t at) {
  return static_cast<std::uint32_t>(get_u16(p, at)) | static_cast<std::uint32_t>(get_u16(p, at + 2)) << 16;
}
void put_u32(std::vector<std::uint8_t>& p, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) p.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}
void put_f32(std::vector<std::uint8_t>& p, double v) { put_u32(p, rigfw::float_bits(static_cast<float>(v))); }

// a float as the shortest text that reads back as the same float
std::string number(double v) { return fmt::format("{}", static_cast<float>(v)); }

LinkOptions link_options(const BusSendOptions& o) {
  return {Millis(static_cast<long long>(std::ceil(o.timeout_s * 1000))), o.retries + 1};
}

// the boards' clients, one per address, made when first asked
class Boards {
 public:
  Boards(Transport& link, LinkOptions options) : link_(link), options_(options) {}
  LinkClient& operator[](const BoardTarget& t) {
    auto it = clients_.find(t.address);
    if (it == clients_.end()) {
      it = clients_.try_emplace(t.address, link_, t.address, options_, fresh_session()).first;
      names_[t.address] = t.name;
    }
    return it->second;
  }

  //! --stats: the round trips per board, per hop (the main board's own; through a leg bus) and per
  //! leg bus, as rig.bus-stats/1.
  void write_stats(std::ostream& out) const {
    io::OrderedJson doc;
    doc["schema"] = "rig.bus-stats/1";
    doc["unit"] = "us";
    std::map<std::string, std::vector<double>> hop, bus;
    auto& boards = doc["boards"] = io::OrderedJson::object();
    for (const auto& [address, c] : clients_) {
      const std::vector<double>& rt = c.counters().round_trip_us;
      const std::string& name = names_.at(address);
      boards[name] = summary(rt, c.counters());
      const bool main = address == rigfw::main_board_address;
      auto& h = hop[main ? "host-main" : "host-main-leg"];
      h.insert(h.end(), rt.begin(), rt.end());
      if (!main) {
        auto& b = bus[fmt::format("leg{}", rigfw::bus_of(address) - rigfw::leg_bus_first)];
        b.insert(b.end(), rt.begin(), rt.end());
      }
    }
    auto& hops = doc["hops"] = io::OrderedJson::object();
    for (const auto& [name, rt] : hop) hops[name] = summary(rt, {});
    auto& buses = doc["buses"] = io::OrderedJson::object();
    for (const auto& [name, rt] : bus) buses[name] = summary(rt, {});
    io::write_json(out, doc, io::JsonLayout::expanded);
  }

 private:
  // p50, p90, p99, max and a histogram of round trips (bins' upper edges in us, the last open)
  static io::OrderedJson summary(std::vector<double> rt, const LinkCounters& c) {
    io::OrderedJson j;
    j["count"] = rt.size();
    if (c.attempts > 0) j["attempts"] = c.attempts, j["restarts"] = c.restarts;
    if (rt.empty()) return j;
    std::sort(rt.begin(), rt.end());
    const auto at = [&](double q) { return rt[static_cast<std::size_t>(q * static_cast<double>(rt.size() - 1) + 0.5)]; };
    j["p50"] = at(0.5), j["p90"] = at(0.9), j["p99"] = at(0.99), j["max"] = rt.back();
    constexpr double edges[] = {50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000, 100000};
    auto& h = j["histogram"] = io::OrderedJson::array();
    std::size_t k = 0;
    for (double e : edges) {
      std::size_t n = 0;
      for (; k < rt.size() && rt[k] <= e; ++k) ++n;
      h.push_back({{"le", e}, {"count", n}});
    }
    h.push_back({{"le", "inf"}, {"count", rt.size() - k}});
    return j;
  }

  Transport& link_;
  LinkOptions options_;
  std::map<std::uint8_t, LinkClient> clients_;
  std::map<std::uint8_t, std::string> names_;
};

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

// ---- the twist stream (mainboard/twist_stream.hpp) ----

struct TwistRow {
  std::uint32_t t_us;
  double v, vn, omega;
};

// the table's rows (t, v, vn, omega, t strictly increasing), times from its first row in whole
// microseconds, with rows put in between where two are more than max_gap apart (the main board
// is linear between rows, so the twist driven is the table's; and no gap outlasts its watchdog)
std::vector<TwistRow> read_twist_table(const std::string& path, std::istream& in_stream, std::uint32_t max_gap_us) {
  io::Input in(path, in_stream);
  io::CsvReader reader(in.stream(), in.name());
  for (const char* joints : {"leg0_theta1", "leg0_steer"})
    if (reader.find(joints)) fail_data(fmt::format("the table has joint columns ({}): stream twist takes t, v, vn, omega", joints), Where{in.name()});
  const std::size_t ct = reader.require("t"), cv = reader.require("v"), cn = reader.require("vn"), cw = reader.require("omega");
  reader.require_increasing(ct);
  std::vector<TwistRow> rows;
  double t0 = 0;
  while (reader.next()) {
    if (rows.empty()) t0 = reader[ct];
    const double t = reader[ct] - t0;
    if (t > 4000) fail_data("a twist table longer than 4000 s: expected one the board's 32-bit microsecond clock can time", reader.where(ct));
    const auto t_us = static_cast<std::uint32_t>(std::llround(t * 1e6));
    const TwistRow r{t_us, reader[cv], reader[cn], reader[cw]};
    if (!rows.empty()) {
      const TwistRow a = rows.back();
      if (t_us <= a.t_us) fail_data("t less than a microsecond after the row before: expected rows at least 1 us apart", reader.where(ct));
      const std::uint32_t gap = t_us - a.t_us;
      const std::uint32_t parts = (gap + max_gap_us - 1) / max_gap_us;
      for (std::uint32_t k = 1; k < parts; ++k) {
        const double w = double(k) / parts;
        rows.push_back({a.t_us + static_cast<std::uint32_t>(std::llround(w * gap)), a.v + w * (r.v - a.v), a.vn + w * (r.vn - a.vn),
                        a.omega + w * (r.omega - a.omega)});
      }
    }
    rows.push_back(r);
  }
  if (rows.empty()) fail_data("the twist table has no rows: expected at least one", Where{in.name()});
  return rows;
}

struct StreamState {
  std::int32_t stream_us = 0;
  std::uint8_t free = 32;
  std::uint16_t late = 0;
  Clock::time_point at;
};

Answer stream_twist(LinkClient& main, const std::vector<TwistRow>& rows, const BusSendOptions& o, std::ostream& err) {
  const auto lead_us = static_cast<std::int64_t>(o.lead_s * 1e6);
  StreamState s{0, 32, 0, Clock::now()};
  auto last_frame = Clock::now();
  // the board's stream clock now, from its last answer and the wall time since
  const auto estimate = [&] { return s.stream_us + std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - s.at).count(); };
  for (std::size_t k = 0; k < rows.size();) {
    const std::int64_t now = estimate();
    const bool needed = k > 0 && static_cast<std::int64_t>(rows[k - 1].t_us) <= now; // the board has no row after its clock
    if (s.free > 0 && (k == 0 || needed || static_cast<std::int64_t>(rows[k].t_us) <= now + lead_us)) {
      std::vector<std::uint8_t> p;
      put_u32(p, rows[k].t_us);
      put_f32(p, rows[k].v);
      put_f32(p, rows[k].vn);
      put_f32(p, rows[k].omega);
      p.push_back(static_cast<std::uint8_t>((k == 0 ? 1 : 0) | (k + 1 == rows.size() ? 2 : 0)));
      const LinkReply r = main.call(MessageId::twist_stream, p, fmt::format("stream twist: row {}", k + 1));
      if (r.id != MessageId::twist_stream_state || r.payload.size() != 7) throw Error(Exit::failed, "stream twist: not a twist_stream_state answer");
      s = {static_cast<std::int32_t>(get_u32(r.payload, 0)), r.payload[4], get_u16(r.payload, 5), Clock::now()};
      last_frame = s.at;
      ++k;
      continue;
    }
    // nothing due: a keep-alive when the link has been quiet for 100 ms, else a short sleep
    if (Clock::now() - last_frame >= std::chrono::milliseconds(100)) {
      main.send(MessageId::keep_alive, {});
      last_frame = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  // the last rows driven: their time on the board's clock, the link kept alive meanwhile
  while (estimate() < static_cast<std::int64_t>(rows.back().t_us)) {
    if (Clock::now() - last_frame >= std::chrono::milliseconds(100)) {
      main.send(MessageId::keep_alive, {});
      last_frame = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (s.late > 0)
    err << fmt::format("bus-send: {} of {} rows reached the main board after their time: the host or the link fell behind "
                       "(the board held the last twist meanwhile)\n",
                       s.late, rows.size());
  Answer a{fmt::format("main stream twist {} rows {} s late {}", rows.size(), number(rows.back().t_us * 1e-6), s.late), {}};
  a.json = {{"board", "main"}, {"stream", "twist"}, {"rows", rows.size()}, {"duration_s", rows.back().t_us * 1e-6}, {"late_rows", s.late}};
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
void start_telemetry(LinkClient& main, TelemetryLog& log, int every_ms) {
  main.on_unasked([&log](const rigfw::FrameHeader& h, const std::uint8_t* p) { log.frame(h, p); });
  (void)main.call(MessageId::telemetry_rate, u16(static_cast<std::uint16_t>(every_ms)), "record: telemetry_rate");
}
void stop_telemetry(LinkClient& main, TelemetryLog& log, std::ostream& err) {
  (void)main.call(MessageId::telemetry_rate, u16(0), "record: telemetry_rate 0");
  main.on_unasked(nullptr);
  log.finish();
  err << fmt::format("bus-send: {} telemetry records{}\n", log.rows(), log.missed() > 0 ? fmt::format(", {} lost on the link", log.missed()) : "");
}

void record(LinkClient& main, const BusSendOptions& o, const io::Streams& streams) {
  const InterruptScope scope;
  TelemetryLog log(streams.out, true);
  start_telemetry(main, log, o.record_every_ms);
  const auto end = o.duration_s > 0 ? Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.duration_s))
                                    : Clock::time_point::max();
  // keep-alives every 100 ms hold off the main board's watchdog
  while (interrupted == 0 && Clock::now() < end) {
    main.listen(std::min<Millis>(Millis(100), std::chrono::duration_cast<Millis>(end - Clock::now()) + Millis(1)));
    main.send(MessageId::keep_alive, {});
  }
  stop_telemetry(main, log, streams.err);
}

} // namespace

bool is_board_command(const std::string& command) {
  for (const char* c : {"ping", "identity", "estop", "reset", "param", "stream", "record"})
    if (command == c) return true;
  return false;
}

void check_board_command(const BusSendOptions& o) {
  if (o.command == "estop" || o.command == "record") require_args(o, 0, 0, "no arguments");
  if (o.command != "stream" && !o.record_file.empty()) fail_usage("--record: only with stream");
  else if (o.command == "ping" || o.command == "identity" || o.command == "reset") {
    require_args(o, 1, 64, "BOARD... (main, leg2.joint1, 'leg*.joint0')");
    (void)all_targets(o.args);
  } else if (o.command == "stream") {
    require_args(o, 1, 2, "twist [FILE] (t, v, vn, omega rows; - or none for stdin)");
    if (o.args[0] != "twist") fail_usage(fmt::format("stream {}: expected twist (body twists to the main board)", o.args[0]));
  } else if (o.command == "param") {
    require_args(o, 2, 3, "get BOARD.NAME, set BOARD.NAME VALUE, save BOARD or list BOARD");
    const std::string& verb = o.args[0];
    if (verb == "set" && o.args.size() != 3) fail_usage("param set: expected BOARD.NAME VALUE");
    if (verb != "set" && o.args.size() != 2) fail_usage(fmt::format("param {}: expected one BOARD{}", verb, verb == "get" ? ".NAME" : ""));
    if (verb != "get" && verb != "set" && verb != "save" && verb != "list") fail_usage(fmt::format("param {}: expected get, set, save or list", verb));
    if (verb == "get" || verb == "set") (void)parameter_targets(o.args[1]);
    else (void)board_targets(o.args[1]);
    if (verb == "set") {
      char* end = nullptr;
      const double v = std::strtod(o.args[2].c_str(), &end);
      if (end != o.args[2].c_str() + o.args[2].size() || o.args[2].empty() || !std::isfinite(v))
        fail_usage(fmt::format("param set: '{}' is not a finite number", o.args[2]));
    }
  }
}

int board_command(const BusSendOptions& o, const std::function<std::unique_ptr<Transport>()>& open, const io::Streams& streams) {
  check_board_command(o);
  // a table streamed is read whole and checked before the port is opened
  std::vector<TwistRow> rows;
  if (o.command == "stream") rows = read_twist_table(o.args.size() > 1 ? o.args[1] : "-", streams.in, 50'000);

  const std::unique_ptr<Transport> link = open();
  Boards boards(*link, link_options(o));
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
    LinkClient& main = boards[{"main", rigfw::main_board_address}];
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
    LinkClient& main = boards[{"main", rigfw::main_board_address}];
    if (o.record_file.empty()) {
      answers.push_back(stream_twist(main, rows, o, streams.err));
    } else {
      io::Output out(o.record_file, streams.out);
      TelemetryLog log(out.stream(), false);
      start_telemetry(main, log, o.record_every_ms);
      answers.push_back(stream_twist(main, rows, o, streams.err));
      stop_telemetry(main, log, streams.err);
      out.commit();
    }
  } else if (o.command == "record") {
    record(boards[{"main", rigfw::main_board_address}], o, streams);
  }
  if (!o.stats_file.empty()) {
    io::Output stats(o.stats_file, streams.out);
    boards.write_stats(stats.stream());
    stats.commit();
  }
  if (o.command == "record") return 0;

  if (o.json) {
    io::OrderedJson doc;
    doc["schema"] = "rig.bus-send/1";
    doc["command"] = o.command;
    auto& list = doc["answers"] = io::OrderedJson::array();
    for (auto& a : answers) list.push_back(std::move(a.json));
    io::write_json(streams.out, doc, io::JsonLayout::expanded);
  } else {
    for (const auto& a : answers) streams.out << a.text << '\n';
  }
  streams.out.flush();
  return 0;
}

} // namespace rig::bus
