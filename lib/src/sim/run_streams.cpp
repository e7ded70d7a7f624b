#include "rig/sim/run_streams.hpp"

#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rig/io/flag_checks.hpp"

namespace rig::sim {

namespace {

enum class Clash { any, not_char_device, not_regular_file };

// `path` names the file open on descriptor `fd` (same device and inode) and, of that kind, the
// two uses clash: a summary over the log's file or pipe (not /dev/null or a terminal); gains
// from the pipe or terminal the reference comes on (a regular file can be opened twice)
bool same_file(const std::string& path, int fd, Clash clash) {
  struct stat a {}, b {};
  if (::stat(path.c_str(), &a) != 0 || ::fstat(fd, &b) != 0) return false;
  if (clash == Clash::not_char_device && S_ISCHR(b.st_mode)) return false;
  if (clash == Clash::not_regular_file && S_ISREG(b.st_mode)) return false;
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// where a name leads: its symlinks followed, also a dangling one (the file it would create)
std::filesystem::path resolved(std::filesystem::path p) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (int hops = 0; hops < 40 && fs::is_symlink(p, ec); ++hops) {
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) break;
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  const fs::path full = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? p : full;
}

// two names of one file (or the same name), also of one that does not exist yet
bool same_path(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (a == b) return true;
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  return resolved(a) == resolved(b);
}

} // namespace

void check_run_streams(const std::string& reference, const std::string& gains, const std::string& summary,
                       const std::string& output) {
  // the log is on standard output when -o is absent or names what descriptor 1 writes to
  const bool log_on_stdout = output.empty() || output == "-" || same_file(output, STDOUT_FILENO, Clash::any);
  // the summary after the log would be appended to the CSV (or, for the file itself, replace it)
  if (!log_on_stdout && !summary.empty() && summary != "-" && same_path(summary, output))
    fail_usage(fmt::format("--summary {}: that is the log's file (-o); give the summary a file of its own", rig::io::clip_text(summary, 100)));
  if (log_on_stdout && summary == "-")
    fail_usage("--summary -: standard output already carries the log; give the summary a file name (--summary run.json)");
  if (log_on_stdout && !summary.empty() && same_file(summary, STDOUT_FILENO, Clash::not_char_device))
    fail_usage(fmt::format("--summary {}: that is the file standard output writes the log to; give the summary a file of its own", rig::io::clip_text(summary, 100)));
  // one reader of standard input
  const bool ref_on_stdin = reference.empty() || reference == "-" || same_file(reference, STDIN_FILENO, Clash::not_regular_file);
  const bool gains_on_stdin = gains == "-" || same_file(gains, STDIN_FILENO, Clash::not_regular_file);
  if (ref_on_stdin && gains_on_stdin)
    fail_usage(fmt::format("--gains {} and the reference both read standard input: give the reference as a file argument "
                           "(sim-run airsat --gains - ref.csv) or the gains as a file", rig::io::clip_text(gains, 100)));
}

} // namespace rig::sim
