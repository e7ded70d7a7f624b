#pragma once
// Checks of a flag's text, run by CLI11 before it converts the value, with short exact messages
// ("--jmax: 0 is out of range: expected a number > 0"). Every numeric flag of every program
// takes one, so nan, inf, 1e400, -1 for a count and a 400-digit range never reach the library.
#include <array>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace rig::io {

//! At most `max` characters of `text`, with "..." when cut: for echoing input in diagnostics.
std::string clip_text(std::string_view text, std::size_t max = 40);

//! The shortest text of a number for a message ("0.1", "1e+300"), never 400 digits.
std::string number_for_message(double v);

//! A finite number in a range; each end closed (>=, <=) or open (>, <), infinite ends mean none.
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
};

//! The text is a finite decimal number within `range` (its end points in the message).
CLI::Validator number_check(NumberRange range);
//! Shorthands: any finite number, > 0, >= 0, and [lo, hi].
CLI::Validator finite_number();
CLI::Validator positive_number();
CLI::Validator non_negative_number();
CLI::Validator number_between(double lo, double hi);
//! A whole number (decimal digits, optional sign) within [lo, hi]: a count, a seed, an index.
CLI::Validator integer_between(long long lo, long long hi);
//! A C identifier ([A-Za-z_][A-Za-z0-9_]*), for names written into C headers; empty allowed.
CLI::Validator c_identifier();

//! The text is a point "X,Y" of two finite numbers (one argument: it never takes the next one).
CLI::Validator point_check();
//! Why `text` is not a point "X,Y" (blanks around each number allowed): "no comma", or what is
//! wrong with a coordinate; empty when it is one, its numbers in `xy`.
std::string point_problem(std::string_view text, std::array<double, 2>& xy);
//! The two numbers of a text that passed point_check().
std::array<double, 2> parse_point(std::string_view text);

//! The text is one of `words` (the message clips what was given and lists what is expected).
CLI::Validator one_of(std::initializer_list<std::string_view> words);

//! Why `text` is not a finite number (empty when it is one; the value in `v`).
std::string parse_finite(std::string_view text, double& v);

} // namespace rig::io
