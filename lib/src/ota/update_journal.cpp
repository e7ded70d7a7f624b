// ota-push's journal (rig/ota/update_journal.hpp).
#include "rig/ota/update_journal.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "rig/io/files.hpp"
#include "rig/io/json.hpp"

namespace rig::ota {

bool UpdateJournal::finished() const {
  return std::all_of(targets.begin(), targets.end(), [](const JournalTarget& t) { return t.stage == "done"; });
}

UpdateJournal read_journal(const std::string& path) {
  const io::Document doc = io::load_json(path);
  io::require_schema(doc, "rig.ota-journal/1");
  const io::Node root = doc.root();
  root.keys({"schema", "image", "sha256", "version", "via", "force", "no_confirm", "targets"});
  UpdateJournal j;
  j.image = root.at("image").string();
  j.sha256 = root.at("sha256").string();
  j.version = root.at("version").string();
  j.via = root.optional<std::string>("via", "bus");
  j.force = root.optional("force", false);
  j.no_confirm = root.optional("no_confirm", false);
  for (const io::Node& t : root.at("targets").items(-1, "targets")) {
    t.keys({"name", "stage"});
    j.targets.push_back({t.at("name").string(), t.at("stage").string()});
  }
  return j;
}

void write_journal(const std::string& path, const UpdateJournal& j) {
  nlohmann::ordered_json doc;
  doc["schema"] = "rig.ota-journal/1";
  doc["image"] = j.image;
  doc["sha256"] = j.sha256;
  doc["version"] = j.version;
  doc["via"] = j.via;
  doc["force"] = j.force;
  doc["no_confirm"] = j.no_confirm;
  doc["targets"] = nlohmann::ordered_json::array();
  for (const JournalTarget& t : j.targets) doc["targets"].push_back({{"name", t.name}, {"stage", t.stage}});
  io::Output out(path);
  out.stream() << doc.dump(2) << '\n';
  out.commit();
}

} // namespace rig::ota
