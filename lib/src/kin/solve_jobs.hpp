#pragma once
// The four jobs of kin-solve, each over an open reader and writer (solve.cpp picks one).
#include <iosfwd>
#include <string_view>

#include "rig/io/csv.hpp"
#include "rig/kin/model.hpp"
#include "rig/kin/solve.hpp"

namespace rig::kin::detail {

//! v, vn, omega -> leg<l>_steer, leg<l>_wheel (or _wheel_rad_s, _motor_rad_s), flags, scale.
int forward_twist(const SolveOptions& options, const Model& model, io::CsvReader& reader, io::CsvWriter& writer,
                  std::ostream& err, const io::Provenance& provenance);
//! leg<l>_steer, leg<l>_wheel -> v, vn, omega, residual (and x, y, theta with --integrate).
int inverse_twist(const SolveOptions& options, const Model& model, io::CsvReader& reader, io::CsvWriter& writer,
                  const io::Provenance& provenance);
//! z, roll, pitch -> leg<l>_theta1, leg<l>_theta2.
int forward_posture(const Model& model, io::CsvReader& reader, io::CsvWriter& writer, const io::Provenance& provenance);
//! leg<l>_theta1, leg<l>_theta2 -> z, roll, pitch, residual.
int inverse_posture(const Model& model, io::CsvReader& reader, io::CsvWriter& writer, const io::Provenance& provenance);

} // namespace rig::kin::detail
