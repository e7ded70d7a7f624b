#pragma once
// JSON documents (doc/design.md, Data contracts): one object with a "schema" member, read strictly
// through Node, a view of one value that knows its document, its JSON pointer (/plant/Q/2) and
// its line:col. A duplicate key is an error where it is given again; a key the reader does not
// know is an error at its line:col with the nearest known key. Keys named "note" or "source", or
// ending in "_note", are comments in every document and may stand anywhere.
#include <initializer_list>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "rig/io/error.hpp"

namespace rig::io {

using Json = nlohmann::json;

struct Place; // where a value and its members' keys stand in the text (json.cpp)
class Node;

//! A parsed document, the name it came from and the places of its values in its text, for
//! diagnostics (a changed `json` keeps the places of the text it was parsed from).
struct Document {
  Json json;
  std::string name;
  std::shared_ptr<const Place> place;
  //! The whole document as a Node (path "").
  [[nodiscard]] Node root() const;
};

//! Parses JSON text; a syntax error or a duplicate key is a data error at its file:line:col.
Document parse_json(std::string_view text, std::string name);
//! Reads a JSON document from a stream.
Document read_json(std::istream& in, std::string name);
//! Reads a JSON file; a missing file exits 66.
Document load_json(const std::string& path);

//! Checks that the document is an object whose "schema" is `expected` (e.g. "rig.gains/1").
void require_schema(const Document& doc, std::string_view expected);
//! The document's schema, which must be one of `accepted`; a document without one is taken as
//! `accepted[0]` when `optional` (a bare problem), else refused like a wrong one.
std::string_view accept_schema(const Document& doc, std::initializer_list<std::string_view> accepted, bool optional = false);

//! One value of a document. Errors name the document and the value's path ("/weights/Q: ..."),
//! key errors also the key's line:col. The document must outlive its nodes.
class Node {
 public:
  Node(const Document& doc, const Json& value, const Place* place, std::string path);

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const Json& json() const { return *value_; }
  [[nodiscard]] const Document& document() const { return *doc_; }
  //! The value's file:line:col.
  [[nodiscard]] Where where() const;
  //! A data error "path: what" in the document.
  [[noreturn]] void fail(std::string_view what) const;
  //! A data error about the value itself: "path is value: expectation".
  [[noreturn]] void refuse(std::string_view expectation) const;

  [[nodiscard]] bool is_null() const { return value_->is_null(); }
  [[nodiscard]] bool is_object() const { return value_->is_object(); }
  [[nodiscard]] bool is_array() const { return value_->is_array(); }
  [[nodiscard]] bool is_number() const { return value_->is_number(); }
  [[nodiscard]] bool is_string() const { return value_->is_string(); }

  // objects
  //! Refuses every key that is not in `known` (nor a comment), at the key's line:col.
  const Node& keys(std::initializer_list<std::string_view> known) const;
  //! Whether the object has `key` (an error when this is not an object).
  [[nodiscard]] bool has(std::string_view key) const;
  //! The member `key`; a missing one is a data error "path: missing member \"key\"".
  [[nodiscard]] Node at(std::string_view key) const;
  //! The member `key`, if there.
  [[nodiscard]] std::optional<Node> find(std::string_view key) const;
  //! The member `key` as a T (number, bool or string), or `fallback` when it is absent.
  template <class T>
  [[nodiscard]] T optional(std::string_view key, T fallback) const {
    const auto v = find(key);
    if (!v) return fallback;
    if constexpr (std::is_same_v<T, bool>) return v->boolean();
    else if constexpr (std::is_arithmetic_v<T>) return static_cast<T>(v->number());
    else return T(v->string());
  }
  //! The members in the order of the text.
  [[nodiscard]] std::vector<std::pair<std::string, Node>> members() const;

  // arrays
  [[nodiscard]] std::size_t size() const;
  //! Item i of an array.
  [[nodiscard]] Node operator[](std::size_t i) const;
  //! The items of an array; `size` of -1 accepts any length, `what` says what they are.
  [[nodiscard]] std::vector<Node> items(int size = -1, std::string_view what = "values") const;

  // scalars
  //! A finite number.
  [[nodiscard]] double number() const;
  //! A number > 0, >= 0, or in [lo, hi].
  [[nodiscard]] double positive() const;
  [[nodiscard]] double non_negative() const;
  [[nodiscard]] double in_range(double lo, double hi) const;
  [[nodiscard]] bool boolean() const;
  [[nodiscard]] std::string string() const;
  //! An array of `size` strings (-1: any).
  [[nodiscard]] std::vector<std::string> strings(int size = -1) const;
  //! A matrix as an array of rows (a 1x1 also as a bare number); -1 accepts any size.
  [[nodiscard]] Eigen::MatrixXd matrix(int rows = -1, int cols = -1) const;
  //! A vector as an array of numbers; -1 accepts any size.
  [[nodiscard]] Eigen::VectorXd vector(int size = -1) const;

 private:
  const Document* doc_;
  const Json* value_;
  const Place* place_;
  std::string path_;
};

} // namespace rig::io
