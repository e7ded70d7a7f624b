#pragma once
// Output documents of lqi-gains: members in a fixed order, one matrix row per line.
#include <iosfwd>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace rig::control {

using OrderedJson = nlohmann::ordered_json;

//! A matrix as an array of rows; a complex vector as [[re, im], ...].
OrderedJson rows_json(const Eigen::MatrixXd& m);
OrderedJson complex_json(const Eigen::VectorXcd& v);

//! Rounds every floating-point number to `digits` significant digits (0: leave as is).
void round_numbers(OrderedJson& j, int digits);

//! Writes an object, two-space indent, each innermost array on one line; an I/O error on failure.
void write_document(std::ostream& out, const OrderedJson& doc);

} // namespace rig::control
