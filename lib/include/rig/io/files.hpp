#pragma once
// Inputs and outputs named by path or "-" (doc/design.md, Data contracts), with the rules a user can
// rely on: what a failed run leaves behind, and what is replaced or written in place.
#include <filesystem>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <string>

namespace rig::io {

//! An input stream from a path, or stdin for "-" or empty. A missing file, a directory or an
//! unreadable file is an error before anything is read (exit 66).
class Input {
 public:
  explicit Input(const std::string& path);
  //! The same, with `standard_input` for "-": std::cin (checked as the process's stdin), or a
  //! stream in memory (whole from the start, as a regular file).
  Input(const std::string& path, std::istream& standard_input);
  std::istream& stream() { return *in_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] bool is_stdin() const { return file_ == nullptr; }
  //! True when the input is a regular file (also on stdin, as `< file`, or a stream in memory): it is whole from the
  //! start, so a program can hold its output until the last row has passed its checks.
  [[nodiscard]] bool is_regular_file() const { return regular_; }

 private:
  std::unique_ptr<std::ifstream> file_;
  std::istream* in_;
  std::string name_;
  bool regular_ = false;
};

//! An output to a path, or stdout for "-" or empty. What happens to the target:
//! - a new file, or a regular file with one link (also through a symlink, to its target): the
//!   output is written to a temporary file in the target's folder and renamed onto it by
//!   commit(), with the old file's mode, owner and group; a run that fails leaves the old file;
//! - a regular file with several hard links, or one in a folder that is not writable: the
//!   output is staged in a temporary file and copied into the target by commit(), so the links
//!   stay and a failed run leaves the old contents; the copy itself is not atomic;
//! - a device, FIFO, socket or process substitution (/dev/fd/N): written in place as the run
//!   goes, like stdout.
//! A directory, or a file the user may not write, is an I/O error (exit 74) before any work.
class Output {
 public:
  explicit Output(const std::string& path);
  //! The same, with `standard_output` for "-" (std::cout, or a stream of a test).
  Output(const std::string& path, std::ostream& standard_output);
  ~Output();
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;
  std::ostream& stream() { return *out_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] bool is_stdout() const { return mode_ == Mode::standard_output; }
  //! True when bytes reach the target as they are written (stdout, a device, a FIFO), so a
  //! table that may fail late is best held whole before it is written.
  [[nodiscard]] bool streams() const { return mode_ == Mode::standard_output || mode_ == Mode::in_place; }
  //! Flushes and puts the output in place; an I/O error if either fails.
  void commit();

 private:
  enum class Mode { standard_output, replace, copy_in, in_place };
  void open_temp(const std::filesystem::path& folder, const std::string& stem);
  Mode mode_ = Mode::standard_output;
  std::unique_ptr<std::ofstream> file_;
  std::ostream* out_;
  std::string name_;
  std::filesystem::path target_; // the file the output ends up in (a symlink resolved)
  std::filesystem::path temp_;   // replace and copy_in: where the output is written first
  bool existed_ = false;
  unsigned mode_bits_ = 0;       // replace: the permission bits, owner and group to carry over
  unsigned owner_ = 0, group_ = 0;
  bool committed_ = false;
};

} // namespace rig::io
