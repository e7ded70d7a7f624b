#pragma once
// What a program's job is given besides its typed options: the standard streams and the
// provenance of the run. Each program is one library function `int job(const Options&,
// const Streams&)`; cmd/<program>.cpp builds both from the command line, a test from strings.
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace rig::io {

//! Which program made an output, and how: written as the "# ..." first comment of a CSV or
//! header, and as the "provenance"/"generator" member of a JSON document.
struct Provenance {
  std::string program;            //!< e.g. "gen-trajectory"
  std::vector<std::string> args;  //!< the command-line arguments after the program name

  //! "gen-trajectory 0.1.0 line --to 4,1" (arguments quoted where a shell would need it).
  [[nodiscard]] std::string text() const;
  //! The same with "# " in front, for CSV comments.
  [[nodiscard]] std::string comment() const;

  //! The provenance of this process's command line.
  static Provenance of(std::string_view program, int argc, char** argv);
};

//! The streams a program's job reads and writes when its options name "-" (or nothing).
struct Streams {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;
  Provenance provenance;
};

} // namespace rig::io
