// Reading JSON documents: nlohmann parses the text (and reports its syntax errors); one pass of
// our own over the then valid text records where each value and key stands, refusing duplicate
// keys (nlohmann would keep the last one silently). Node (json_node.cpp) reads the values.
#include <cmath>
#include <fstream>
#include <istream>
#include <iterator>
#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "json_place.hpp"
#include "rig/io/files.hpp"
#include "rig/io/json.hpp"

namespace rig::io {

namespace {

// line and column (from 1) of a byte offset in text
Where place_of(std::string_view text, std::size_t byte, const std::string& name) {
  Where w{name, 1, 1};
  // a byte-order mark takes no column (as the scanner below counts)
  const std::size_t start = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  for (std::size_t i = start; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++w.line;
      w.col = 1;
    } else {
      ++w.col;
    }
  }
  return w;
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

// How deep arrays and objects may nest in a document: far beyond any model or problem, and
// shallow enough that the scan's recursion and its paths stay small.
constexpr int max_depth = 256;

// one pass over text that nlohmann has accepted (RFC 8259), so only the places need finding
class Scanner {
 public:
  Scanner(std::string_view text, const std::string& name) : t_(text), name_(name) {
    if (t_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3; // nlohmann skips a byte-order mark
  }

  Place value(const std::string& path, int depth = 0) {
    space();
    Place p;
    p.line = line_;
    p.col = col_;
    const char c = t_[i_];
    if ((c == '{' || c == '[') && depth >= max_depth)
      fail_data(fmt::format("arrays and objects nested too deeply: expected at most {} levels", max_depth), Where{name_, line_, col_});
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
        p.items.push_back(value(path + "/" + key.text, depth + 1));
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
        p.items.push_back(value(nested ? fmt::format("{}/{}", path, n) : std::string(), depth + 1));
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

} // namespace rig::io
