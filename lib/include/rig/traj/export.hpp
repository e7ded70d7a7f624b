#pragma once
// Writing samples: CSV (streamed), a rig.trajectory/1 JSON document, or a C header for boards.
#include <iosfwd>
#include <span>
#include <string>
#include <vector>
#include <string_view>

#include "rig/io/c_header.hpp"
#include "rig/io/streams.hpp"
#include "rig/traj/heading.hpp"
#include "rig/traj/profile.hpp"
#include "rig/traj/sampler.hpp"

namespace rig::traj {

enum class Format { csv, json, header };


//! What the outputs say about a trajectory besides its samples.
struct ExportInfo {
  std::vector<std::string> comments; //!< comment lines received (a waypoint table's), carried through
  io::Provenance provenance; //!< the program and its arguments
  std::string shape;       //!< subcommand
  double period_s = 0;
  double length_m = 0;     //!< arc length of the path(s)
  double motion_time_s = 0;
  int precision = 0;       //!< significant digits, 0 = shortest round trip
  std::string name = "traj"; //!< C identifier prefix for the header (empty: traj)
  io::CScalar scalar = io::CScalar::float_type; //!< the header's type
  ProfileLimits limits;      //!< the timing limits the trajectory was made with
  HeadingSpec heading;       //!< the heading policy (its text in the JSON document)
};

//! CSV with the columns of sample_columns, streamed from the sampler.
void write_csv(Sampler& sampler, std::ostream& out, const ExportInfo& info);
//! CSV of samples in memory.
void write_csv(std::span<const Sample> samples, std::ostream& out, const ExportInfo& info);
//! {"schema": "rig.trajectory/1", "period_s", "samples", "length_m", "motion_time_s", "limits",
//! "heading", "columns": [...], "data": {"t": [...], ...}}.
void write_json(std::span<const Sample> samples, std::ostream& out, const ExportInfo& info);
//! A C header (thesis 5.1.1) in the style of rig/io/c_header.hpp: NAME_SAMPLES and NAME_PERIOD_S
//! defined, one const float (or double) array name_<column> per column.
void write_c_header(std::span<const Sample> samples, std::ostream& out, const ExportInfo& info);

} // namespace rig::traj
