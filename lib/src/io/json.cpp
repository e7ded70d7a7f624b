#include <cmath>
#include <fstream>
#include <istream>
#include <iterator>
#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "rig/io/json.hpp"
#include "rig/io/files.hpp"

namespace rig::io {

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

} // namespace

Document parse_json(std::string_view text, std::string name) {
  try {
    return Document{Json::parse(text.begin(), text.end()), std::move(name)};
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

void require_schema(const Document& doc, std::string_view expected) {
  if (!doc.json.is_object()) fail_data(fmt::format("expected a JSON object with \"schema\": \"{}\", got {}", expected, kind_of(doc.json)), Where{doc.name});
  const auto it = doc.json.find("schema");
  if (it == doc.json.end()) fail_data(fmt::format("no \"schema\" member: expected \"schema\": \"{}\"", expected), Where{doc.name});
  if (!it->is_string() || it->get<std::string>() != expected)
    fail_data(fmt::format("schema is {}: expected \"{}\"", it->dump(), expected), Where{doc.name});
}

const Json& member(const Document& doc, const Json& object, std::string_view key, std::string_view path) {
  if (!object.is_object()) fail_data(fmt::format("{}: expected an object, got {}", path, kind_of(object)), Where{doc.name});
  const auto it = object.find(key);
  if (it == object.end()) fail_data(fmt::format("{}: missing member \"{}\"", path.empty() ? "/" : path, key), Where{doc.name});
  return *it;
}

double number(const Document& doc, const Json& value, std::string_view path) {
  if (!value.is_number()) fail_data(fmt::format("{}: expected a number, got {}", path, kind_of(value)), Where{doc.name});
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail_data(fmt::format("{}: expected a finite number", path), Where{doc.name});
  return v;
}

Eigen::MatrixXd matrix(const Document& doc, const Json& value, std::string_view path, int rows, int cols) {
  // a 1x1 matrix may be written as a bare number
  if (value.is_number() && (rows == -1 || rows == 1) && (cols == -1 || cols == 1)) {
    Eigen::MatrixXd m(1, 1);
    m(0, 0) = number(doc, value, path);
    return m;
  }
  const std::string want = fmt::format("{} rows of {} numbers", rows < 0 ? std::string("rows") : std::to_string(rows),
                                       cols < 0 ? std::string("n") : std::to_string(cols));
  if (!value.is_array() || value.empty())
    fail_data(fmt::format("{}: expected a matrix as an array of rows, got {}", path, kind_of(value)), Where{doc.name});
  const auto r = static_cast<int>(value.size());
  if (rows >= 0 && r != rows) fail_data(fmt::format("{}: expected {}, got {} rows", path, want, r), Where{doc.name});
  if (!value[0].is_array()) fail_data(fmt::format("{}/0: expected a row (array of numbers), got {}", path, kind_of(value[0])), Where{doc.name});
  const auto c = static_cast<int>(value[0].size());
  if (cols >= 0 && c != cols) fail_data(fmt::format("{}/0: expected {} numbers in a row, got {}", path, cols, c), Where{doc.name});
  Eigen::MatrixXd m(r, c);
  for (int i = 0; i < r; ++i) {
    const Json& row = value[static_cast<std::size_t>(i)];
    if (!row.is_array() || static_cast<int>(row.size()) != c)
      fail_data(fmt::format("{}/{}: expected a row of {} numbers, got {}", path, i, c, kind_of(row)), Where{doc.name});
    for (int j = 0; j < c; ++j) m(i, j) = number(doc, row[static_cast<std::size_t>(j)], fmt::format("{}/{}/{}", path, i, j));
  }
  return m;
}

Eigen::VectorXd vector(const Document& doc, const Json& value, std::string_view path, int size) {
  if (!value.is_array()) fail_data(fmt::format("{}: expected an array of numbers, got {}", path, kind_of(value)), Where{doc.name});
  const auto n = static_cast<int>(value.size());
  if (size >= 0 && n != size) fail_data(fmt::format("{}: expected {} numbers, got {}", path, size, n), Where{doc.name});
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = number(doc, value[static_cast<std::size_t>(i)], fmt::format("{}/{}", path, i));
  return v;
}

Json to_json(const Eigen::MatrixXd& m) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

Json to_json_vector(const Eigen::VectorXd& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

namespace {
// the JSON pointer of the first non-finite number (JSON has none: nlohmann would print null)
std::string first_nonfinite(const Json& v, const std::string& path) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) return path.empty() ? "/" : path;
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (auto p = first_nonfinite(v[i], fmt::format("{}/{}", path, i)); !p.empty()) return p;
  } else if (v.is_object()) {
    for (const auto& [key, item] : v.items())
      if (auto p = first_nonfinite(item, path + "/" + key); !p.empty()) return p;
  }
  return {};
}
} // namespace

void write_json(std::ostream& out, const Json& doc) {
  if (const std::string where = first_nonfinite(doc, ""); !where.empty())
    fail_operation(fmt::format("the result holds a non-finite number at {}; nothing was written", where));
  out << doc.dump(2) << '\n';
  if (!out) fail_io("cannot write the output");
}

} // namespace rig::io
