#pragma once
// kin-solve's job as a library call: a CSV stream in, a CSV stream out, row by row.
#include <iosfwd>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "rig/io/streams.hpp"

namespace rig::kin {

//! How wheel speeds appear in the CSV: rim speed in m/s, or wheel and motor shaft speed in rad/s.
enum class Units { rim, motor };

//! What kin-solve does (see man/man1/kin-solve.1).
struct SolveOptions {
  std::string model = "wheel-leg";   //!< model name in share/rig or a path
  bool posture = false;              //!< z, roll, pitch <-> theta1, theta2 instead of the twist
  bool inverse = false;              //!< from the legs to the body
  bool integrate = false;            //!< with inverse twist: also the pose x, y, theta over t
  Units units = Units::rim;          //!< wheel speed columns
  Eigen::Vector2d centre{0.0, 0.0};  //!< the body point the twist is given at (m, body frame)
  double hold_speed_mps = 1e-6;      //!< wheels slower than this hold their hip angle
  int precision = 0;                 //!< significant digits; 0 = shortest exact
  bool summary = false;              //!< print counts of flagged rows to the diagnostics stream
  //! Write nothing before the whole input has passed (for a regular file, whose last row may
  //! be bad): a failure then leaves the output empty instead of partial.
  bool hold_whole_output = false;
  bool unbuffered = false; //!< -u: every row flushed as it is written
  int input_fd = -1;       //!< the input's descriptor, when known: what is held is flushed whenever a read of it would wait
};

//! kin-solve's options: the job and its table's files ("-": the streams).
struct KinSolveOptions {
  SolveOptions solve;        //!< the job; hold_whole_output is decided from the files
  std::string input = "-";   //!< input CSV table
  std::string output = "-";  //!< output CSV table, replaced only when the run succeeds
};

//! The whole program: opens the table and its output, then solve(). A regular input file is
//! whole from the start, so a streamed output is held until its last row has passed.
int kin_solve(const KinSolveOptions& options, const io::Streams& streams);

//! Runs one job over a table; diagnostics of bad input are thrown as rig::Error with the place.
//! Returns the exit status (0).
int solve(const SolveOptions& options, std::istream& in, const std::string& in_name, std::ostream& out,
          std::ostream& diagnostics, const io::Provenance& provenance);

//! Column names of leg l, as in doc/design.md ("leg2_steer").
std::string leg_column(int leg, std::string_view what);

} // namespace rig::kin
