// RunInputs (run_inputs.hpp): the --set overrides parsed and applied, the documents hashed as
// read, and the summary's "inputs" object.
#include "rig/sim/run_inputs.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rig/io/files.hpp"
#include "rig/io/json_override.hpp"
#include "rig/version.hpp"
#include "rigfw/sha256.hpp"

namespace rig::sim {

namespace {

std::string label_of(const Override& o) { return fmt::format("--set {}.{}={}", o.document, o.path, o.text); }

std::string document_list(const std::vector<std::string>& documents) {
  std::string out;
  for (const auto& d : documents) out += (out.empty() ? "" : " or ") + d + ".PATH";
  return out;
}

} // namespace

std::string sha256_hex(std::string_view bytes) {
  rigfw::Sha256 sha;
  sha.update(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  std::uint8_t digest[rigfw::sha256_digest_bytes];
  sha.finish(digest);
  std::string hex;
  for (const std::uint8_t b : digest) hex += fmt::format("{:02x}", b);
  return hex;
}

Override parse_override(std::string_view argument) {
  const std::size_t eq = argument.find('=');
  const std::size_t dot = argument.find('.');
  if (eq == std::string_view::npos || dot == std::string_view::npos || dot > eq || dot == 0 || dot + 1 == eq)
    fail_usage(fmt::format("--set {}: expected DOCUMENT.PATH=VALUE, e.g. model.valve.max_duty=0.8", argument));
  return Override{std::string(argument.substr(0, dot)), std::string(argument.substr(dot + 1, eq - dot - 1)),
                  std::string(argument.substr(eq + 1))};
}

RunInputs::RunInputs(io::Provenance provenance, const std::vector<std::string>& overrides,
                     std::initializer_list<std::string_view> documents)
    : provenance_(std::move(provenance)), documents_(documents.begin(), documents.end()) {
  for (const std::string& argument : overrides) {
    Override o = parse_override(argument);
    if (std::find(documents_.begin(), documents_.end(), o.document) == documents_.end())
      fail_usage(fmt::format("{}: this plant has no document \"{}\": expected {}", label_of(o), o.document, document_list(documents_)));
    for (const Override& before : overrides_)
      if (before.document == o.document && before.path == o.path)
        fail_usage(fmt::format("{}: {}.{} is set twice: expected each path once", label_of(o), o.document, o.path));
    overrides_.push_back(std::move(o));
  }
}

io::Document RunInputs::load(std::string_view document, const std::string& name, const std::filesystem::path& file) {
  // the bytes as read, hashed, then parsed as every loader parses them
  io::Input in(file.string());
  const std::string text((std::istreambuf_iterator<char>(in.stream())), std::istreambuf_iterator<char>());
  if (in.stream().bad()) fail_io("cannot read", Where{in.name()});
  io::Document doc = io::parse_json(text, in.name());
  read_.push_back(Read{std::string(document), name, sha256_hex(text)});
  for (const Override& o : overrides_) {
    if (o.document != document) continue;
    set_[o.document + "." + o.path] = io::override_value(doc.json, o.path, o.text, label_of(o), o.document);
  }
  return doc;
}

void RunInputs::blame_override(std::string_view document, const Error& e) const {
  if (e.code() != Exit::data) return;
  for (const Override& o : overrides_) {
    if (o.document != document) continue;
    // the reader's message starts with the value's JSON pointer: /events/0/torque_Nm
    std::string pointer = "/" + o.path;
    std::replace(pointer.begin(), pointer.end(), '.', '/');
    const std::string_view m = e.message();
    if (m.starts_with(pointer) && (m.size() == pointer.size() || m[pointer.size()] == ' ' || m[pointer.size()] == ':'))
      throw Error(Exit::usage, fmt::format("{}: {}", label_of(o), m));
  }
}

void RunInputs::none(std::string_view document) {
  for (const Override& o : overrides_)
    if (o.document == document)
      fail_usage(fmt::format("{}: no {} was given: expected --{} NAME with the value to change", label_of(o), document, document));
  read_.push_back(Read{std::string(document), std::nullopt, std::nullopt});
}

io::Json RunInputs::json() const {
  io::Json j;
  j["program"] = provenance_.program;
  j["version"] = rig::version;
  j["arguments"] = provenance_.args;
  if (seed_) j["seed"] = *seed_;
  for (const Read& r : read_) j[r.document] = r.name ? io::Json{{"name", *r.name}, {"sha256", *r.sha256}} : io::Json(nullptr);
  j["set"] = set_;
  return j;
}

} // namespace rig::sim
