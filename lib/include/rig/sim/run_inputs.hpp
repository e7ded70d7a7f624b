#pragma once
// What a simulator run was given, recorded in its summary ("inputs"): the program, its version
// and command line, the seed, each document read (model, scenario) by the name it was asked for
// and the SHA-256 of the bytes read, and the --set PATH=VALUE overrides applied to them. The
// overrides are applied here, to the documents as read, before a plant's reader checks them.
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rig/io/error.hpp"
#include "rig/io/json.hpp"
#include "rig/io/streams.hpp"

namespace rig::sim {

//! One --set: "model.valve.max_duty=0.8" is document "model", path "valve.max_duty", text "0.8".
struct Override {
  std::string document; //!< the document it changes: "model" or "scenario"
  std::string path;     //!< the value's dotted path in that document
  std::string text;     //!< VALUE as given
};

//! A --set argument split at its first '=' and its first '.' (a usage error without them).
Override parse_override(std::string_view argument);

class RunInputs {
 public:
  //! `documents`: what the plant reads ("model", "scenario"); a --set of another document, a
  //! malformed one, or the same path set twice is a usage error here, before any file is read.
  RunInputs(io::Provenance provenance, const std::vector<std::string>& overrides,
            std::initializer_list<std::string_view> documents);

  //! Reads document `document` from `file` (found for `name`), records `name` and the SHA-256 of
  //! the bytes read, and applies the --set of that document (usage errors: override_value).
  io::Document load(std::string_view document, const std::string& name, const std::filesystem::path& file);
  //! load(), then `parse(document)` (a plant's reader); a value the reader refuses that a --set
  //! gave is a usage error naming the --set (exit 2), not a data error at the file's line.
  template <class Parse>
  auto read(std::string_view document, const std::string& name, const std::filesystem::path& file, Parse parse) {
    const io::Document doc = load(document, name, file);
    try {
      return parse(doc);
    } catch (const Error& e) {
      blame_override(document, e);
      throw;
    }
  }
  //! Records that no such document was given (null in the summary); a --set of it is a usage error.
  void none(std::string_view document);
  //! Records the run's seed.
  void seed(std::uint64_t seed) { seed_ = seed; }

  //! The summary's "inputs" object: {"program", "version", "arguments", "seed" (if any), one
  //! member per document ({"name", "sha256"} or null), "set": {PATH: value as set}}.
  [[nodiscard]] io::Json json() const;

 private:
  // rethrows a data error about an overridden value as a usage error of its --set
  void blame_override(std::string_view document, const Error& e) const;
  struct Read {
    std::string document;
    std::optional<std::string> name, sha256; // empty when the document was not given
  };
  io::Provenance provenance_;
  std::vector<Override> overrides_;
  std::vector<std::string> documents_;
  std::vector<Read> read_;
  io::Json set_ = io::Json::object();
  std::optional<std::uint64_t> seed_;
};

//! The SHA-256 of bytes as 64 lowercase hex digits (FIPS 180-4).
std::string sha256_hex(std::string_view bytes);

} // namespace rig::sim
