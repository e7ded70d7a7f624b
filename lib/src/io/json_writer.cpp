// The one JSON writer: a matrix is printed one row per line, scalars and flat arrays inline, so
// a gains file reads (and diffs) like the matrices it holds. Numbers print as nlohmann prints
// them (the shortest text that reads back, with ".0" on whole floats).
#include <cmath>
#include <ostream>
#include <string>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rig/io/json_writer.hpp"

namespace rig::io {

namespace {

bool is_flat(const OrderedJson& j) {
  if (!j.is_array()) return !j.is_object();
  for (const auto& v : j)
    if (v.is_array() || v.is_object()) return false;
  return true;
}

std::string scalar(const OrderedJson& j) { return j.dump(-1, ' ', false, OrderedJson::error_handler_t::replace); }

void emit(std::string& out, const OrderedJson& j, int indent, JsonLayout layout) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  if (!j.is_array() && !j.is_object()) {
    out += scalar(j);
    return;
  }
  if (j.empty()) {
    out += j.is_array() ? "[]" : "{}";
    return;
  }
  if (j.is_array() && layout == JsonLayout::rows && is_flat(j)) {
    // inline with spaces inside the brackets, "[ 1, 2 ]", so every number stands alone between
    // separators (golden-file tolerances compare fields split at spaces and commas)
    out += "[ ";
    for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + scalar(j[i]);
    out += " ]";
    return;
  }
  if (j.is_array()) {
    out += "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out += inner;
      emit(out, j[i], indent + 2, layout);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += pad + "]";
    return;
  }
  out += "{\n";
  std::size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    out += inner + scalar(OrderedJson(it.key())) + ": ";
    emit(out, it.value(), indent + 2, layout);
    out += i + 1 < j.size() ? ",\n" : "\n";
  }
  out += pad + "}";
}

// the JSON pointer of the first non-finite number, or ""
std::string first_nonfinite(const OrderedJson& v, const std::string& path) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) return path.empty() ? "/" : path;
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (auto p = first_nonfinite(v[i], fmt::format("{}/{}", path, i)); !p.empty()) return p;
  } else if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it)
      if (auto p = first_nonfinite(it.value(), path + "/" + it.key()); !p.empty()) return p;
  }
  return {};
}

} // namespace

OrderedJson rows_json(const Eigen::MatrixXd& m) {
  OrderedJson rows = OrderedJson::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    OrderedJson row = OrderedJson::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(m(i, k));
    rows.push_back(std::move(row));
  }
  return rows;
}

OrderedJson complex_json(const Eigen::VectorXcd& v) {
  OrderedJson out = OrderedJson::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back({v(i).real(), v(i).imag()});
  return out;
}

double round_digits(double v, int digits) {
  if (digits <= 0 || !std::isfinite(v)) return v;
  return std::stod(fmt::format("{:.{}g}", v, digits));
}

void round_numbers(OrderedJson& j, int digits) {
  if (digits <= 0) return;
  if (j.is_number_float()) {
    j = round_digits(j.get<double>(), digits);
  } else if (j.is_array() || j.is_object()) {
    for (auto& v : j) round_numbers(v, digits);
  }
}

void write_json(std::ostream& out, const OrderedJson& doc, JsonLayout layout) {
  if (const std::string where = first_nonfinite(doc, ""); !where.empty())
    fail_operation(fmt::format("the result holds a non-finite number at {}; nothing was written", where));
  std::string text;
  emit(text, doc, 0, layout);
  out << text << '\n';
  out.flush();
  if (!out) fail_io("cannot write the output");
}

} // namespace rig::io
