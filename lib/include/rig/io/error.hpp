#pragma once
// Errors that carry a place (file:line:col) and an exit status to the program's diagnostics.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rig {

//! Exit status of every program (doc/design.md, Errors and exit status).
enum class Exit : int {
  ok = 0,        //!< success
  failed = 1,    //!< the operation failed: no stabilizing solution, diverged, no answer
  usage = 2,     //!< bad command line
  data = 65,     //!< bad input data
  no_input = 66, //!< an input file is missing
  io = 74,       //!< an I/O error
};

//! Where a value came from; line and col count from 1, 0 means unknown.
struct Where {
  std::string file;
  std::size_t line = 0;
  std::size_t col = 0;
  //! "file:line:col", "file:line", "file" or "" as far as known.
  [[nodiscard]] std::string str() const;
};

//! The one exception type of the host tools: a message, its place and the exit status.
class Error : public std::runtime_error {
 public:
  Error(Exit code, std::string message, Where where = {});
  [[nodiscard]] Exit code() const noexcept { return code_; }
  [[nodiscard]] const Where& where() const noexcept { return where_; }
  [[nodiscard]] const std::string& message() const noexcept { return message_; }
  //! The diagnostic line: "program: file:line:col: message".
  [[nodiscard]] std::string diagnostic(std::string_view program) const;

 private:
  Exit code_;
  Where where_;
  std::string message_;
};

//! Shorthands for the common kinds of error.
[[noreturn]] void fail_data(std::string message, Where where = {});
[[noreturn]] void fail_usage(std::string message);
[[noreturn]] void fail_operation(std::string message);
[[noreturn]] void fail_io(std::string message, Where where = {});

} // namespace rig
