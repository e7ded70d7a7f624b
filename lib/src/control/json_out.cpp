// Readable output documents: a matrix is printed one row per line, scalars and flat arrays
// inline, so a gains file reads (and diffs) like the matrices it holds.
#include <ostream>
#include <string>

#include <fmt/format.h>

#include "rig/control/json_out.hpp"
#include "rig/io/error.hpp"

namespace rig::control {

namespace {

bool is_flat(const OrderedJson& j) {
  if (!j.is_array()) return !j.is_object();
  for (const auto& v : j)
    if (v.is_array() || v.is_object()) return false;
  return true;
}

void emit(std::string& out, const OrderedJson& j, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  if (j.is_array() && is_flat(j)) {
    // inline with spaces inside the brackets, "[ 1, 2 ]", so every number stands alone between
    // separators (golden-file tolerances compare fields split at spaces and commas)
    if (j.empty()) {
      out += "[]";
      return;
    }
    out += "[ ";
    for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
    out += " ]";
    return;
  }
  if (is_flat(j) || j.empty()) {
    out += j.dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
    return;
  }
  if (j.is_array()) {
    out += "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out += inner;
      emit(out, j[i], indent + 2);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += pad + "]";
    return;
  }
  out += "{\n";
  std::size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    out += inner + OrderedJson(it.key()).dump() + ": ";
    emit(out, it.value(), indent + 2);
    out += i + 1 < j.size() ? ",\n" : "\n";
  }
  out += pad + "}";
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

void round_numbers(OrderedJson& j, int digits) {
  if (digits <= 0) return;
  if (j.is_number_float()) {
    j = std::stod(fmt::format("{:.{}g}", j.get<double>(), digits));
  } else if (j.is_array() || j.is_object()) {
    for (auto& v : j) round_numbers(v, digits);
  }
}

void write_document(std::ostream& out, const OrderedJson& doc) {
  std::string text;
  emit(text, doc, 0);
  out << text << '\n';
  out.flush();
  if (!out) fail_io("cannot write the output");
}

} // namespace rig::control
