// Reading JSON documents: nlohmann parses the text (and reports its syntax errors); one pass of
// our own over the then valid text records where each value and key stands, refusing duplicate
// keys (nlohmann would keep the last one silently). Node reads values with their paths.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <istream>
#include <iterator>
#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "rig/io/files.hpp"
#include "rig/io/json.hpp"

namespace rig::io {

//! A value's line:col; for an object, its keys (in the text's order) with their places and
//! items[i] the value of keys[i]; for an array, its items.
struct Place {
  struct Key {
    std::string text;
    std::size_t line = 0, col = 0;
  };
  std::size_t line = 0, col = 0;
  std::vector<Key> keys;
  std::vector<Place> items;
};

namespace {

// line and column (from 1) of a byte offset in text
Where place_of(std::string_view text, std::size_t byte, const std::string& name) {
  Where w{name, 1, 1};
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++w.line;
      w.col = 1;
    } else {
      ++w.col;
    }
  }
  return w;
}

std::string kind_of(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return fmt::format("an array of {}", v.size());
  return "an object";
}

// appends code point c as UTF-8
void put_utf8(std::string& out, std::uint32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

// one pass over text that nlohmann has accepted (RFC 8259), so only the places need finding
class Scanner {
 public:
  Scanner(std::string_view text, const std::string& name) : t_(text), name_(name) {
    if (t_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3; // nlohmann skips a byte-order mark
  }

  Place value(const std::string& path) {
    space();
    Place p;
    p.line = line_;
    p.col = col_;
    const char c = t_[i_];
    if (c == '{') {
      next();
      space();
      while (t_[i_] != '}') {
        space();
        Place::Key key{{}, line_, col_};
        key.text = string();
        for (const Place::Key& k : p.keys)
          if (k.text == key.text)
            fail_data(fmt::format("{}: duplicate key \"{}\": it was given at {}:{} already", path.empty() ? "/" : path, key.text, k.line, k.col),
                      Where{name_, key.line, key.col});
        space();
        next(); // ':'
        p.items.push_back(value(path + "/" + key.text));
        p.keys.push_back(std::move(key));
        space();
        if (t_[i_] == ',') next();
      }
      next();
    } else if (c == '[') {
      next();
      space();
      for (std::size_t n = 0; t_[i_] != ']'; ++n) {
        space();
        // a path for what may hold keys; a long array of numbers needs none
        const bool nested = t_[i_] == '{' || t_[i_] == '[';
        p.items.push_back(value(nested ? fmt::format("{}/{}", path, n) : std::string()));
        space();
        if (t_[i_] == ',') next();
      }
      next();
    } else if (c == '"') {
      (void)string();
    } else {
      while (i_ < t_.size() && std::string_view(",]} \t\r\n").find(t_[i_]) == std::string_view::npos) next();
    }
    return p;
  }

 private:
  void next() {
    if (t_[i_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++i_;
  }
  void space() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\r' || t_[i_] == '\n')) next();
  }
  std::uint32_t hex4() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = t_[i_];
      v = v * 16 + static_cast<std::uint32_t>(h <= '9' ? h - '0' : (h | 0x20) - 'a' + 10);
      next();
    }
    return v;
  }
  // a string's decoded text, as nlohmann keeps it
  std::string string() {
    std::string out;
    next(); // '"'
    while (t_[i_] != '"') {
      if (t_[i_] != '\\') {
        out += t_[i_];
        next();
        continue;
      }
      next();
      const char e = t_[i_];
      next();
      switch (e) {
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          std::uint32_t c = hex4();
          if (c >= 0xD800 && c < 0xDC00) { // a surrogate pair
            next();
            next();
            c = 0x10000 + ((c - 0xD800) << 10) + (hex4() - 0xDC00);
          }
          put_utf8(out, c);
          break;
        }
        default: out += e; // " \ /
      }
    }
    next();
    return out;
  }

  std::string_view t_;
  const std::string& name_;
  std::size_t i_ = 0, line_ = 1, col_ = 1;
};

// keys that are comments in every document
bool is_comment(std::string_view key) {
  return key == "note" || key == "source" || (key.size() > 5 && key.substr(key.size() - 5) == "_note");
}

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

std::string schema_list(std::initializer_list<std::string_view> accepted) {
  std::string s;
  std::size_t i = 0;
  for (auto a : accepted) s += fmt::format("{}\"{}\"", i++ == 0 ? "" : i == accepted.size() ? " or " : ", ", a);
  return s;
}

} // namespace

Document parse_json(std::string_view text, std::string name) {
  Document doc;
  try {
    doc.json = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    // nlohmann reports the byte after the offending token; point at the token itself
    const std::size_t byte = e.byte == 0 ? 0 : e.byte - 1;
    std::string what = e.what();
    const auto cut = what.find("syntax error");
    if (cut != std::string::npos) what = what.substr(cut);
    fail_data(fmt::format("invalid JSON: {}", what), place_of(text, byte, name));
  } catch (const Json::out_of_range& e) {
    // a number too large for a double (1e999): name it and point at it
    const std::string what = e.what();
    const auto q = what.find('\'');
    const std::string token = q == std::string::npos ? std::string() : what.substr(q + 1, what.rfind('\'') - q - 1);
    const auto at = token.empty() ? std::string_view::npos : text.find(token);
    Where where = at == std::string_view::npos ? Where{name} : place_of(text, at, name);
    fail_data(fmt::format("a number is out of the range of a double: {}", token.empty() ? what : token), std::move(where));
  }
  doc.place = std::make_shared<const Place>(Scanner(text, name).value(""));
  doc.name = std::move(name);
  return doc;
}

Document read_json(std::istream& in, std::string name) {
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail_io("cannot read", Where{name});
  return parse_json(text, std::move(name));
}

Document load_json(const std::string& path) {
  Input in(path);
  return read_json(in.stream(), in.name());
}

Node Document::root() const { return Node(*this, json, place.get(), ""); }

std::string_view accept_schema(const Document& doc, std::initializer_list<std::string_view> accepted, bool optional) {
  const std::string_view first = *accepted.begin();
  if (!doc.json.is_object())
    fail_data(fmt::format("expected a JSON object with \"schema\": \"{}\", got {}", first, kind_of(doc.json)), Where{doc.name});
  const auto it = doc.json.find("schema");
  if (it == doc.json.end()) {
    if (optional) return first;
    fail_data(fmt::format("no \"schema\" member: expected \"schema\": \"{}\"", first), Where{doc.name});
  }
  if (it->is_string())
    for (auto a : accepted)
      if (it->get<std::string>() == a) return a;
  fail_data(fmt::format("schema is {}: expected {}", it->dump(), schema_list(accepted)), Where{doc.name});
}

void require_schema(const Document& doc, std::string_view expected) { (void)accept_schema(doc, {expected}); }

// ---- Node

Node::Node(const Document& doc, const Json& value, const Place* place, std::string path)
    : doc_(&doc), value_(&value), place_(place), path_(std::move(path)) {}

Where Node::where() const {
  if (place_ == nullptr) return Where{doc_->name};
  return Where{doc_->name, place_->line, place_->col};
}

void Node::fail(std::string_view what) const { fail_data(fmt::format("{}: {}", path_.empty() ? "/" : path_, what), Where{doc_->name}); }

void Node::refuse(std::string_view expectation) const {
  // a number as the diagnostics print numbers (5, not 5.0); anything else as its JSON text
  const std::string value = is_number() ? fmt::format("{}", value_->get<double>()) : value_->dump();
  fail_data(fmt::format("{} is {}: {}", path_.empty() ? "/" : path_, value, expectation), Where{doc_->name});
}

const Node& Node::keys(std::initializer_list<std::string_view> known) const {
  if (!is_object()) fail(fmt::format("expected an object, got {}", kind_of(*value_)));
  if (place_ == nullptr) return *this;
  for (const Place::Key& k : place_->keys) {
    if (is_comment(k.text) || (path_.empty() && k.text == "schema")) continue;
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
