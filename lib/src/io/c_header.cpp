// C headers for the boards in one style (c_header.hpp): guard, #defines, const arrays, literals.
#include "rig/io/c_header.hpp"

#include <cmath>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rig/io/flag_checks.hpp"

namespace rig::io {

namespace {

bool letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool digit(char c) { return c >= '0' && c <= '9'; }

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return out;
}

} // namespace

CScalar parse_c_scalar(std::string_view text) {
  if (text == "float") return CScalar::float_type;
  if (text == "double") return CScalar::double_type;
  fail_usage(fmt::format("--scalar '{}' is not known; expected float or double", clip_text(text)));
}

std::string c_literal(double v, CScalar scalar, int precision) {
  if (!std::isfinite(v)) fail_operation(fmt::format("{} cannot be written as a C literal; expected a finite number", v));
  std::string s;
  if (scalar == CScalar::float_type) {
    const auto f = static_cast<float>(v);
    if (!std::isfinite(f))
      fail_operation(fmt::format("{} is beyond the range of a float; expected --scalar double", number_for_message(v)));
    // N digits are the value's own, not those of its nearest float
    s = precision > 0 ? fmt::format("{:.{}g}", v, precision) : fmt::format("{}", f);
  } else {
    s = precision > 0 ? fmt::format("{:.{}g}", v, precision) : fmt::format("{}", v);
  }
  // "2" is an int and "2f" no C at all: a point or an exponent makes it a floating literal
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return scalar == CScalar::float_type ? s + "f" : s;
}

bool is_c_identifier(std::string_view text) {
  if (text.empty() || !letter(text.front())) return false;
  for (char c : text)
    if (!letter(c) && !digit(c)) return false;
  return true;
}

CHeader::CHeader(std::string name, std::string_view kind, CScalar scalar, int precision, std::string_view flag)
    : name_(std::move(name)), scalar_(scalar), precision_(precision) {
  if (!is_c_identifier(name_))
    fail_usage(fmt::format("{} '{}' is not a C identifier: expected a letter or '_', then letters, digits or '_'", flag,
                           clip_text(name_)));
  guard_ = macro(fmt::format("{}_H", upper(kind)));
}

std::string CHeader::identifier(std::string_view item) const {
  return name_.back() == '_' ? fmt::format("{}{}", name_, item) : fmt::format("{}_{}", name_, item);
}

std::string CHeader::macro(std::string_view item) const { return upper(identifier(item)); }

void CHeader::comment(std::string_view text) {
  std::string safe;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || c == '\r') safe += ' ';
    else if (c == '*' && i + 1 < text.size() && text[i + 1] == '/') safe += "* ";
    else safe += c;
  }
  comments_ += fmt::format("/* {} */\n", safe);
}

std::string CHeader::count(std::string_view item, long long n) {
  std::string m = macro(item);
  body_ += fmt::format("#define {} {}\n", m, n);
  return m;
}

void CHeader::scalar(std::string_view item, double v) {
  body_ += fmt::format("#define {} {}\n", macro(item), c_literal(v, scalar_, precision_));
}

void CHeader::array(std::string_view item, std::span<const double> values, std::string_view size, std::size_t per_line) {
  const char* type = scalar_ == CScalar::float_type ? "float" : "double";
  std::string text = fmt::format("\nstatic const {} {}[{}] = {{", type, identifier(item), size);
  for (std::size_t k = 0; k < values.size(); ++k) {
    text += (k % per_line == 0) ? "\n  " : " ";
    text += c_literal(values[k], scalar_, precision_);
    if (k + 1 < values.size()) text += ',';
  }
  body_ += text + "\n};\n";
}

void CHeader::matrix(std::string_view item, std::span<const double> row_major, std::size_t rows, std::size_t cols,
                     std::string_view rows_size, std::string_view cols_size) {
  const char* type = scalar_ == CScalar::float_type ? "float" : "double";
  std::string text = fmt::format("\nstatic const {} {}[{}][{}] = {{\n", type, identifier(item), rows_size, cols_size);
  for (std::size_t i = 0; i < rows; ++i) {
    text += "  { ";
    for (std::size_t j = 0; j < cols; ++j) {
      if (j > 0) text += ", ";
      text += c_literal(row_major[i * cols + j], scalar_, precision_);
    }
    text += i + 1 < rows ? " },\n" : " }\n";
  }
  body_ += text + "};\n";
}

std::string CHeader::finish() const {
  return fmt::format("{0}#ifndef {1}\n#define {1}\n\n{2}\n#endif /* {1} */\n", comments_, guard_, body_);
}

} // namespace rig::io
