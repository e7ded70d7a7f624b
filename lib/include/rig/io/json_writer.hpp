#pragma once
// Writing JSON documents: members in the order they were set, two-space indent, each matrix row
// on one line, and never a NaN or infinity (JSON has none: a result holding one is refused).
#include <iosfwd>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace rig::io {

//! A document being written: members keep the order they were set in.
using OrderedJson = nlohmann::ordered_json;

//! How arrays are laid out: `rows` puts each innermost array on one line ("[ 1, 2 ]"), so a
//! matrix reads one row per line; `expanded` puts every item on its own line (a long column).
enum class JsonLayout { rows, expanded };

//! A matrix as an array of rows; a complex vector as [[re, im], ...].
OrderedJson rows_json(const Eigen::MatrixXd& m);
OrderedJson complex_json(const Eigen::VectorXcd& v);

//! `v` rounded to `digits` significant digits (0: as is): the double nearest its %.{digits}g text.
double round_digits(double v, int digits);
//! Rounds every floating-point number of a document to `digits` significant digits (0: none).
void round_numbers(OrderedJson& j, int digits);

//! Writes a document and a newline; a non-finite number fails the operation before anything is
//! written, a stream that fails is an I/O error.
void write_json(std::ostream& out, const OrderedJson& doc, JsonLayout layout = JsonLayout::rows);

} // namespace rig::io
