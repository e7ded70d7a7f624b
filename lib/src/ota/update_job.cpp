// ota-push's update and rollback of boards over their bus (rig/ota/commands.hpp): everything the
// user gave is checked first (the image as the board will check it, the targets, the journal),
// then the port is opened and the boards' updates run (board_jobs.hpp), each stage written to the
// journal; the summary (or --json) is written when all have ended.
#include <arpa/inet.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <ostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "board_jobs.hpp"
#include "rig/io/error.hpp"
#include "rig/ota/commands.hpp"
#include "rig/ota/image_file.hpp"
#include "rig/ota/image_server.hpp"
#include "rig/ota/update_journal.hpp"
#include "rig/sim/run_inputs.hpp"
#include "rigfw/bus_address.hpp"
#include "rigfw/leg_messages.hpp"

namespace rig::ota {

namespace {

// the boards of `board`'s type among the targets; the others are skipped, and said so
std::vector<bus::BoardTarget> of_type(const std::vector<bus::BoardTarget>& targets, rigfw::OtaBoard board, std::ostream& err) {
  std::vector<bus::BoardTarget> kept, skipped;
  for (const auto& t : targets) ((rigfw::node_of(t.address) == rigfw::hip_board) == (board == rigfw::OtaBoard::hip) ? kept : skipped).push_back(t);
  if (kept.empty())
    fail_usage(fmt::format("the image is for {} boards, and the targets name none (joint0 is a leg's hip/wheel board, joint1 and joint2 its spring joints)",
                           board_name(board)));
  if (!skipped.empty()) {
    std::string names;
    for (const auto& t : skipped) names += (names.empty() ? "" : ", ") + t.name;
    err << fmt::format("ota-push: skipping {} (not {} boards)\n", names, board_name(board));
  }
  return kept;
}

// the result as the summary says it: a rollback's success is "rolled back"
std::string result_word(BoardUpdate::Result r, const std::string& what) {
  return what == "rollback" && r == BoardUpdate::Result::updated ? "rolled back" : result_name(r);
}

// where the image server listens, and the address the boards are told
struct HttpPlace {
  std::string listen;
  std::uint16_t port = 0;
  std::array<std::uint8_t, 4> told{};
};

std::array<std::uint8_t, 4> ipv4(const std::string& text, const char* flag) {
  std::array<std::uint8_t, 4> ip{};
  in_addr a{};
  if (::inet_pton(AF_INET, text.c_str(), &a) != 1) fail_usage(fmt::format("{} {}: expected an IPv4 address (the boards' WiFi reaches it)", flag, text));
  std::memcpy(ip.data(), &a.s_addr, 4);
  return ip;
}

HttpPlace http_place(const UpdateJobOptions& o) {
  HttpPlace h;
  const auto colon = o.http_listen.rfind(':');
  h.listen = o.http_listen.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = o.http_listen.substr(colon + 1);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != 0 || p < 0 || p > 65535) fail_usage(fmt::format("--http-listen {}: expected ADDR[:PORT], the port 0 to 65535", o.http_listen));
    h.port = static_cast<std::uint16_t>(p);
  }
  const std::string told = o.http_address.empty() ? h.listen : o.http_address;
  if (told == "0.0.0.0") fail_usage("--http-listen 0.0.0.0: name the address the boards reach it at with --http-address");
  h.told = ipv4(told, o.http_address.empty() ? "--http-listen" : "--http-address");
  return h;
}

// the summary table, or the JSON report (rig.ota-push/1)
void report(const std::vector<BoardJob>& jobs, const std::string& what, const std::string& image, bool json, std::ostream& out) {
  if (json) {
    nlohmann::ordered_json doc;
    doc["schema"] = "rig.ota-push/1";
    doc["command"] = what;
    if (!image.empty()) doc["image"] = image;
    doc["targets"] = nlohmann::ordered_json::array();
    bool ok = true;
    for (const BoardJob& j : jobs) {
      const BoardUpdate& u = j.update;
      ok = ok && u.result() != BoardUpdate::Result::failed;
      nlohmann::ordered_json t;
      t["board"] = j.target.name;
      t["from"] = slot_text(u.before());
      t["to"] = slot_text(u.goal());
      t["running"] = slot_text(u.running());
      t["result"] = result_word(u.result(), what);
      t["image_bytes"] = u.image_bytes();
      t["bytes_sent"] = u.bytes_sent();
      t["seconds"] = std::round(j.seconds() * 1000) / 1000;
      t["message"] = u.message();
      doc["targets"].push_back(std::move(t));
    }
    doc["ok"] = ok;
    out << doc.dump(2) << '\n';
    return;
  }
  out << fmt::format("{:<12} {:<8} {:<8} {:<11} {:>8} {:>8}  {}\n", "board", "from", "to", "result", "bytes", "seconds", "note");
  for (const BoardJob& j : jobs) {
    const BoardUpdate& u = j.update;
    out << fmt::format("{:<12} {:<8} {:<8} {:<11} {:>8} {:>8.1f}  {}\n", j.target.name, slot_text(u.before()), slot_text(u.goal()),
                       result_word(u.result(), what), u.bytes_sent(), j.seconds(), u.message());
  }
}

int exit_status(const std::vector<BoardJob>& jobs, std::ostream& err, const std::string& what) {
  int failed = 0;
  for (const BoardJob& j : jobs)
    if (j.update.result() == BoardUpdate::Result::failed) {
      err << fmt::format("ota-push: {}: {}\n", j.target.name, j.update.message());
      ++failed;
    }
  if (failed > 0) err << fmt::format("ota-push: {} of {} boards not {}\n", failed, jobs.size(), what);
  return failed > 0 ? 1 : 0;
}

} // namespace

int ota_push_update(const UpdateJobOptions& o, const io::Streams& streams) {
  if (o.via != "bus" && o.via != "wifi")
    fail_usage(fmt::format("--via {}: expected bus (the push in chunks through the main board) or wifi (the boards fetch the image from ota-push's HTTP server)", o.via));
  const std::optional<HttpPlace> http = o.via == "wifi" ? std::optional<HttpPlace>(http_place(o)) : std::nullopt;
  // the journal: a resumed run's targets and image, or a fresh one (never over an unfinished one)
  UpdateJournal journal;
  std::string image_path = o.image;
  std::vector<std::string> patterns = o.link.targets;
  if (o.resume) {
    if (!std::filesystem::exists(o.journal)) throw Error(Exit::no_input, fmt::format("--resume: no journal '{}' to resume", o.journal));
    journal = read_journal(o.journal);
    if (!o.link.targets.empty()) fail_usage("--resume takes its targets from the journal; name none");
    if (image_path.empty()) image_path = journal.image;
    patterns.clear();
    for (const JournalTarget& t : journal.targets)
      if (t.stage != "done") patterns.push_back(t.name);
    if (patterns.empty()) {
      streams.err << fmt::format("ota-push: every board in '{}' was updated; nothing to resume\n", o.journal);
      std::filesystem::remove(o.journal);
      return 0;
    }
  } else {
    if (image_path.empty()) fail_usage("--image IMAGE is required (or a subcommand: status, confirm, reboot, rollback, pack, inspect, keygen)");
    if (patterns.empty()) fail_usage("name the boards to update: 'leg*.joint*', leg1.joint2, ...");
    if (std::filesystem::exists(o.journal)) {
      const UpdateJournal old = read_journal(o.journal);
      if (!old.finished())
        fail_usage(fmt::format("'{}' holds an unfinished update to {} ({}): take it up with --resume, or remove the file", o.journal, old.version, old.image));
    }
  }
  // the image, checked as the board will check it
  const std::vector<std::uint8_t> image = read_binary_file(image_path);
  std::optional<PublicKey> key;
  if (!o.key.empty()) key = read_public_key(o.key);
  const ImageCheck checked = check_image(image, image_path, key);
  const std::string digest = sim::sha256_hex({reinterpret_cast<const char*>(image.data()), image.size()});
  if (o.resume && journal.sha256 != digest)
    fail_data(fmt::format("this is not the image the journal's update sends (its SHA-256 is {}); give --image {}", journal.sha256, journal.image),
              Where{image_path});
  const std::vector<bus::BoardTarget> targets = of_type(leg_board_targets(patterns), checked.header.board, streams.err);

  if (o.resume && journal.via != o.via)
    fail_usage(fmt::format("the journal's update went --via {}; resume it so (--via {})", journal.via, journal.via));
  if (!o.resume) {
    journal = UpdateJournal{image_path, digest, version_text(checked.header.version), o.via, o.force, o.no_confirm, {}};
    for (const auto& t : targets) journal.targets.push_back({t.name, "pending"});
  }

  // over WiFi the boards fetch the image from our server, on a thread of its own from now on
  std::unique_ptr<ImageServer> server;
  UpdateOptions u;
  if (http) {
    ImageServerOptions so;
    so.listen = http->listen;
    so.port = http->port;
    // the path from the header (the file's name may hold anything a request line cannot)
    const std::string path = fmt::format("/{}-{}.rigimg", board_name(checked.header.board), version_text(checked.header.version));
    server = std::make_unique<ImageServer>(image, path, so);
    u.wifi = FetchFrom{http->told, server->port(), server->path()};
  }
  u.force = o.resume ? journal.force : o.force;
  u.no_confirm = o.resume ? journal.no_confirm : o.no_confirm;
  u.boot_wait = std::chrono::duration<double>(o.boot_wait_s);
  std::vector<BoardJob> jobs;
  for (const auto& t : targets) {
    UpdateOptions each = u;
    // a resumed transfer goes on from the board's offset
    for (const JournalTarget& jt : journal.targets)
      if (jt.name == t.name && (jt.stage == "sending" || jt.stage == "fetching")) each.resume = o.resume;
    jobs.push_back({t, BoardUpdate(image, checked.header, each)});
  }

  // the port, then the journal: a run that cannot reach the robot leaves none behind
  const auto transport = open_robot(o.link);
  write_journal(o.journal, journal);
  bus::LinkGroup group(*transport, link_options(o.link));
  ProgressView view(streams.err, o.progress);
  drive_jobs(group, jobs, view, [&](const BoardJob& j) {
    for (JournalTarget& jt : journal.targets)
      if (jt.name == j.target.name)
        jt.stage = j.update.ended() ? (j.update.result() == BoardUpdate::Result::failed ? "failed" : "done") : BoardUpdate::stage_name(j.update.stage());
    write_journal(o.journal, journal);
  }, http.has_value());
  report(jobs, "update", image_path, o.link.json, streams.out);
  // every board has ended, well or not (the summary says which): nothing is left to resume
  std::filesystem::remove(o.journal);
  return exit_status(jobs, streams.err, "updated");
}

int ota_push_rollback(const RollbackOptions& o, const io::Streams& streams) {
  if (o.link.targets.empty()) fail_usage("name the boards to roll back: 'leg*.joint*', leg1.joint2, ...");
  const std::vector<bus::BoardTarget> targets = leg_board_targets(o.link.targets);
  UpdateOptions u;
  u.boot_wait = std::chrono::duration<double>(o.boot_wait_s);
  u.force = o.force;
  std::vector<BoardJob> jobs;
  for (const auto& t : targets) jobs.push_back({t, BoardUpdate(u)});
  const auto transport = open_robot(o.link);
  bus::LinkGroup group(*transport, link_options(o.link));
  ProgressView view(streams.err, o.progress);
  drive_jobs(group, jobs, view, [](const BoardJob&) {});
  report(jobs, "rollback", "", o.link.json, streams.out);
  return exit_status(jobs, streams.err, "rolled back");
}

} // namespace rig::ota
