#pragma once
// C headers for the boards, one style for every program that writes one (lqi-gains gains,
// gen-trajectory references):
//
//   /* comments */
//   #ifndef REF_TRAJECTORY_H          guard: NAME in capitals, the kind, _H
//   #define REF_TRAJECTORY_H
//   #define REF_SAMPLES 38            whole numbers and scalars: #define NAME_ITEM, in capitals
//   #define REF_PERIOD_S 2.0f
//   static const float ref_t[REF_SAMPLES] = { ... };     arrays: name_item, as the name is given
//   #endif /* REF_TRAJECTORY_H */
//
// Literals are the shortest text that reads back to the same float (with the 'f' suffix) or,
// in the double variant, the same double; always with a point or an exponent.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace rig::io {

//! The type of a header's numbers: float (the boards') or double.
enum class CScalar { float_type, double_type };

//! Parses "float" or "double" (a usage error naming --scalar otherwise).
CScalar parse_c_scalar(std::string_view text);

//! A C floating literal of `v`: shortest round trip in the type ("0.1f", "2.0f", "1e-05f"; "0.1"
//! for double), or `precision` significant digits of `v` when > 0. Not finite, or beyond a float's
//! range in the float variant: the operation fails (exit 1).
std::string c_literal(double v, CScalar scalar, int precision = 0);

//! True for a C identifier: a letter or '_', then letters, digits or '_' (not empty).
bool is_c_identifier(std::string_view text);

//! Builds one header in the house style.
class CHeader {
 public:
  //! `name` starts every identifier (NAME_ITEM; a name ending in '_' gets no second one), `kind`
  //! names the guard (NAME_KIND_H). A name that is not a C identifier is a usage error naming `flag`.
  CHeader(std::string name, std::string_view kind, CScalar scalar, int precision, std::string_view flag);

  //! One comment line; "*/" and line breaks in `text` are defused so the comment cannot end early.
  void comment(std::string_view text);
  //! #define NAME_ITEM n; returns the macro's name (for array sizes). `item` in capitals.
  std::string count(std::string_view item, long long n);
  //! #define NAME_ITEM literal.
  void scalar(std::string_view item, double v);
  //! static const T name_item[size] = { ... }, `per_line` numbers a line.
  void array(std::string_view item, std::span<const double> values, std::string_view size, std::size_t per_line = 8);
  //! static const T name_item[rows][cols] = { { ... }, ... }, one row a line; `row_major` values.
  void matrix(std::string_view item, std::span<const double> row_major, std::size_t rows, std::size_t cols,
              std::string_view rows_size, std::string_view cols_size);
  //! The whole header, guard closed.
  [[nodiscard]] std::string finish() const;

 private:
  [[nodiscard]] std::string macro(std::string_view item) const;
  [[nodiscard]] std::string identifier(std::string_view item) const;
  std::string name_, guard_, comments_, body_;
  CScalar scalar_;
  int precision_;
};

} // namespace rig::io
