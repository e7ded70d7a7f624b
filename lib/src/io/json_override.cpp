// override_value (json_override.hpp): a dotted path resolved in a document, member by member,
// and a command-line text read as the type of the value it replaces.
#include "rig/io/json_override.hpp"

#include <charconv>
#include <vector>

#include <fmt/format.h>

#include "json_place.hpp"
#include "rig/io/error.hpp"

namespace rig::io {

namespace {

std::vector<std::string_view> split_path(std::string_view path) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

// the members of an object, for a message: "a, b, c" (comments left out: they are not values)
std::string member_list(const Json& object) {
  std::string out;
  for (const auto& [key, value] : object.items()) {
    if (is_comment_key(key) || key == "schema") continue;
    out += (out.empty() ? "" : ", ") + key;
  }
  return out.empty() ? std::string("none") : out;
}

// an array index: decimal digits only
bool parse_index(std::string_view part, std::size_t& index) {
  if (part.empty() || part.find_first_not_of("0123456789") != std::string_view::npos) return false;
  const auto r = std::from_chars(part.data(), part.data() + part.size(), index);
  return r.ec == std::errc();
}

// a JSON value from text, if it is one
std::optional<Json> json_of(std::string_view text) {
  Json v = Json::parse(text.begin(), text.end(), nullptr, false);
  if (v.is_discarded()) return std::nullopt;
  return v;
}

} // namespace

Json override_value(Json& doc, std::string_view path, std::string_view text, std::string_view label, std::string_view document) {
  Json* at = &doc;
  std::string walked(document); // the path so far, for messages
  for (const std::string_view part : split_path(path)) {
    const std::string here = walked;
    if (part.empty()) fail_usage(fmt::format("{}: an empty name in the path after {}: expected NAME.NAME...", label, here));
    if (at->is_object()) {
      const auto it = at->find(part);
      if (it == at->end())
        fail_usage(fmt::format("{}: {} has no member \"{}\": its members are {}", label, here, part, member_list(*at)));
      at = &*it;
    } else if (at->is_array()) {
      std::size_t index = 0;
      if (!parse_index(part, index) || index >= at->size())
        fail_usage(fmt::format("{}: {} is an array of {}: expected an index 0 to {}, got \"{}\"", label, here, at->size(),
                               at->empty() ? 0 : at->size() - 1, part));
      at = &(*at)[index];
    } else {
      fail_usage(fmt::format("{}: {} is {}, which has no member \"{}\"", label, here, kind_of(*at), part));
    }
    walked += '.';
    walked += part;
  }
  // the new value, read as the type of the old one
  const std::optional<Json> parsed = json_of(text);
  const auto refuse = [&](std::string_view expected) {
    fail_usage(fmt::format("{}: {} is {} ({}): expected {}, got \"{}\"", label, walked, kind_of(*at), at->dump(), expected, text));
  };
  Json value;
  if (at->is_object()) {
    fail_usage(fmt::format("{}: {} is an object: expected a path to one of its members: {}", label, walked, member_list(*at)));
  } else if (at->is_number()) {
    if (!parsed || !parsed->is_number()) refuse("a number");
    value = *parsed;
  } else if (at->is_boolean()) {
    if (!parsed || !parsed->is_boolean()) refuse("true or false");
    value = *parsed;
  } else if (at->is_array()) {
    if (!parsed || !parsed->is_array()) refuse("a JSON array such as [1, 2]");
    value = *parsed;
  } else if (at->is_string()) {
    value = std::string(text);
  } else { // null: any JSON value, else the text as a string
    value = parsed ? *parsed : Json(std::string(text));
  }
  *at = value;
  return value;
}

} // namespace rig::io
