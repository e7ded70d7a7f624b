#pragma once
// The subcommands of lqi-gains, callable in-process: each reads its input, writes its output
// and returns the exit status (errors are thrown as rig::Error).
#include <optional>
#include <string>

#include "rig/io/c_header.hpp"
#include "rig/io/streams.hpp"

namespace rig::control {

//! What lqi-gains design writes.
enum class GainsFormat {
  json,   //!< a rig.gains/1 document
  header, //!< a C header for the boards
};

//! lqi-gains design [DOCUMENT] [--plant P] [--dt S] [--integral-scale K] [--format json|header]
//! [--prefix ID] [--scalar float|double]
struct DesignOptions {
  std::string document;                 //!< a rig.design/1 path or name in share/rig, "-" for the input; empty: --plant's default
  std::string plant;                    //!< replaces the document's plant; alone: its default design
  std::optional<double> dt_s;           //!< overrides the document's dt (0 = continuous)
  std::optional<double> integral_scale; //!< overrides the document's integral_scale
  GainsFormat format = GainsFormat::json;
  std::string prefix;                   //!< C identifier prefix for the header (default: PLANT)
  io::CScalar scalar = io::CScalar::float_type; //!< the header's type
  std::string output = "-";
  int precision = 0;                    //!< significant digits; 0 = shortest round trip
};
int lqi_gains_design(const DesignOptions& o, const io::Streams& streams);

//! lqi-gains care|dare [FILE]: a rig.riccati/1 problem (A, B, Q, R, optional N) in, the solution out.
struct RiccatiOptions {
  std::string input = "-";
  std::string output = "-";
  int precision = 0;
};
int lqi_gains_care(const RiccatiOptions& o, const io::Streams& streams);
int lqi_gains_dare(const RiccatiOptions& o, const io::Streams& streams);

//! lqi-gains c2d [FILE] [--dt S]: a rig.lti/1 model (A, B, dt) in, its ZOH discretization out.
struct C2dOptions {
  std::string input = "-";
  std::string output = "-";
  std::optional<double> dt_s;
  int precision = 0;
};
int lqi_gains_c2d(const C2dOptions& o, const io::Streams& streams);

} // namespace rig::control
