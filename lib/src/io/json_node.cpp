// Node: one value of a document with its path and place. Keys are checked against what the
// reader knows, values against what it expects; every error names the document and the path.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "json_place.hpp"
#include "rig/io/json.hpp"

namespace rig::io {

std::string kind_of(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return fmt::format("an array of {}", v.size());
  return "an object";
}

bool is_comment_key(std::string_view key) {
  return key == "note" || key == "source" || (key.size() > 5 && key.substr(key.size() - 5) == "_note");
}

namespace {

// Levenshtein distance, for "did you mean"
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

} // namespace

Node Document::root() const { return Node(*this, json, place.get(), ""); }

Node::Node(const Document& doc, const Json& value, const Place* place, std::string path)
    : doc_(&doc), value_(&value), place_(place), path_(std::move(path)) {}

Where Node::where() const {
  if (place_ == nullptr) return Where{doc_->name};
  return Where{doc_->name, place_->line, place_->col};
}

void Node::fail(std::string_view what) const { fail_data(fmt::format("{}: {}", path_.empty() ? "/" : path_, what), where()); }

void Node::refuse(std::string_view expectation) const {
  // a number as the diagnostics print numbers (5, not 5.0); anything else as its JSON text
  const std::string value = is_number() ? fmt::format("{}", value_->get<double>()) : value_->dump();
  fail_data(fmt::format("{} is {}: {}", path_.empty() ? "/" : path_, value, expectation), where());
}

const Node& Node::keys(std::initializer_list<std::string_view> known) const {
  if (!is_object()) fail(fmt::format("expected an object, got {}", kind_of(*value_)));
  if (place_ == nullptr) return *this;
  for (const Place::Key& k : place_->keys) {
    if (is_comment_key(k.text) || (path_.empty() && k.text == "schema")) continue;
    if (std::find(known.begin(), known.end(), k.text) != known.end()) continue;
    // the nearest known key, when it is near enough to be a slip
    std::string_view best;
    std::size_t best_d = std::string::npos;
    for (auto kn : known)
      if (const std::size_t d = edit_distance(k.text, kn); d < best_d) best_d = d, best = kn;
    std::string list;
    for (auto kn : known) list += (list.empty() ? "" : ", ") + std::string(kn);
    const std::string hint = best_d <= std::max<std::size_t>(2, best.size() / 3) ? fmt::format(": did you mean \"{}\"?", best) : "";
    fail_data(fmt::format("{}: unknown key \"{}\"{} expected one of {}", path_.empty() ? "/" : path_, k.text,
                          hint.empty() ? ":" : hint, list),
              Where{doc_->name, k.line, k.col});
  }
  return *this;
}

bool Node::has(std::string_view key) const { return find(key).has_value(); }

std::optional<Node> Node::find(std::string_view key) const {
  if (!is_object()) fail(fmt::format("expected an object, got {}", kind_of(*value_)));
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  const Place* child = nullptr;
  if (place_ != nullptr)
    for (std::size_t i = 0; i < place_->keys.size(); ++i)
      if (place_->keys[i].text == key) child = &place_->items[i];
  return Node(*doc_, *it, child, fmt::format("{}/{}", path_, key));
}

Node Node::at(std::string_view key) const {
  auto v = find(key);
  if (!v) fail(fmt::format("missing member \"{}\"", key));
  return *std::move(v);
}

std::vector<std::pair<std::string, Node>> Node::members() const {
  if (!is_object()) fail(fmt::format("expected an object, got {}", kind_of(*value_)));
  std::vector<std::pair<std::string, Node>> out;
  if (place_ != nullptr) {
    for (const Place::Key& k : place_->keys) out.emplace_back(k.text, at(k.text));
  } else {
    for (const auto& [k, v] : value_->items()) out.emplace_back(k, at(k));
  }
  return out;
}

std::size_t Node::size() const { return value_->size(); }

Node Node::operator[](std::size_t i) const {
  const Place* child = place_ != nullptr && i < place_->items.size() ? &place_->items[i] : nullptr;
  return Node(*doc_, (*value_)[i], child, fmt::format("{}/{}", path_, i));
}

std::vector<Node> Node::items(int size, std::string_view what) const {
  if (!is_array()) fail(fmt::format("expected an array of {}, got {}", what, kind_of(*value_)));
  const auto n = static_cast<int>(value_->size());
  if (size >= 0 && n != size) fail(fmt::format("expected {} {}, got {}", size, what, n));
  std::vector<Node> out;
  for (std::size_t i = 0; i < value_->size(); ++i) out.push_back((*this)[i]);
  return out;
}

double Node::number() const {
  if (!is_number()) fail(fmt::format("expected a number, got {}", kind_of(*value_)));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double Node::positive() const {
  const double v = number();
  if (!(v > 0)) refuse("expected a positive number");
  return v;
}

double Node::non_negative() const {
  const double v = number();
  if (v < 0) refuse("expected a number >= 0");
  return v;
}

double Node::in_range(double lo, double hi) const {
  const double v = number();
  if (!(v >= lo && v <= hi)) refuse(fmt::format("expected a value in [{}, {}]", lo, hi));
  return v;
}

bool Node::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false");
  return value_->get<bool>();
}

std::string Node::string() const {
  if (!is_string()) fail(fmt::format("expected a string, got {}", kind_of(*value_)));
  return value_->get<std::string>();
}

std::vector<std::string> Node::strings(int size) const {
  std::vector<std::string> out;
  for (const Node& v : items(size, "names")) out.push_back(v.string());
  return out;
}

Eigen::MatrixXd Node::matrix(int rows, int cols) const {
  // a 1x1 matrix may be written as a bare number
  if (is_number() && (rows == -1 || rows == 1) && (cols == -1 || cols == 1)) {
    Eigen::MatrixXd m(1, 1);
    m(0, 0) = number();
    return m;
  }
  const std::string want = fmt::format("{} rows of {} numbers", rows < 0 ? std::string("rows") : std::to_string(rows),
                                       cols < 0 ? std::string("n") : std::to_string(cols));
  if (!is_array() || value_->empty()) fail(fmt::format("expected a matrix as an array of rows, got {}", kind_of(*value_)));
  const auto r = static_cast<int>(value_->size());
  if (rows >= 0 && r != rows) fail(fmt::format("expected {}, got {} rows", want, r));
  const Node first = (*this)[0];
  if (!first.is_array()) first.fail(fmt::format("expected a row (array of numbers), got {}", kind_of(first.json())));
  const auto c = static_cast<int>(first.size());
  if (cols >= 0 && c != cols) first.fail(fmt::format("expected {} numbers in a row, got {}", cols, c));
  Eigen::MatrixXd m(r, c);
  for (int i = 0; i < r; ++i) {
    const Node row = (*this)[static_cast<std::size_t>(i)];
    if (!row.is_array() || static_cast<int>(row.size()) != c)
      row.fail(fmt::format("expected a row of {} numbers, got {}", c, kind_of(row.json())));
    for (int j = 0; j < c; ++j) m(i, j) = row[static_cast<std::size_t>(j)].number();
  }
  return m;
}

Eigen::VectorXd Node::vector(int size) const {
  if (!is_array()) fail(fmt::format("expected an array of numbers, got {}", kind_of(*value_)));
  const auto n = static_cast<int>(value_->size());
  if (size >= 0 && n != size) fail(fmt::format("expected {} numbers, got {}", size, n));
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = (*this)[static_cast<std::size_t>(i)].number();
  return v;
}

} // namespace rig::io
