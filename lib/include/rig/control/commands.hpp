#pragma once
// The subcommands of lqi-gains, callable in-process: each reads its input, writes its output
// and returns the exit status (errors are thrown as rig::Error).
#include <optional>
#include <string>

namespace rig::control {

//! lqi-gains design [DOCUMENT] [--plant P] [--dt S] [--integral-scale K] [--format json|header]
//! [--prefix ID] [--scalar float|double]
struct DesignOptions {
  std::string document;                 //!< a rig.design/1 path or name in share/rig; empty: --plant's default
  std::string plant;                    //!< replaces the document's plant; alone: its default design
  std::optional<double> dt_s;           //!< overrides the document's dt (0 = continuous)
  std::optional<double> integral_scale; //!< overrides the document's integral_scale
  std::string format = "json";          //!< "json" (rig.gains/1) or "header" (C)
  std::string prefix;                   //!< C identifier prefix for --format header (default: PLANT)
  std::string scalar = "float";         //!< the header's type: float or double
  std::string output = "-";
  int precision = 0;                    //!< significant digits; 0 = shortest round trip
};
int run_design(const DesignOptions& o, const std::string& provenance);

//! lqi-gains care|dare [FILE]: a rig.riccati/1 problem (A, B, Q, R, optional N) in, the solution out.
struct RiccatiOptions {
  std::string input = "-";
  std::string output = "-";
  int precision = 0;
};
int run_care(const RiccatiOptions& o, const std::string& provenance);
int run_dare(const RiccatiOptions& o, const std::string& provenance);

//! lqi-gains c2d [FILE] [--dt S]: a rig.lti/1 model (A, B, dt) in, its ZOH discretization out.
struct C2dOptions {
  std::string input = "-";
  std::string output = "-";
  std::optional<double> dt_s;
  int precision = 0;
};
int run_c2d(const C2dOptions& o, const std::string& provenance);

} // namespace rig::control
