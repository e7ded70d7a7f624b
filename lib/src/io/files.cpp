#include "rig/io/files.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "rig/io/error.hpp"

namespace rig::io {

namespace fs = std::filesystem;

namespace {

// a path that names a file descriptor of this process (/dev/stdout, /dev/fd/N, /proc/self/fd/N):
// always written in place, and appended to, since replacing or truncating what it points at
// would cut the descriptor off or undo the shell's >>
bool names_a_descriptor(const std::string& path) {
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"})
    if (path.rfind(prefix, 0) == 0) return true;
  return path == "/dev/stdout" || path == "/dev/stderr";
}

// the file a chain of symlinks ends at (the link itself when it dangles at the last step)
fs::path follow_links(fs::path p) {
  std::error_code ec;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) break;
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  return p;
}

std::string reason(int err) { return err == EACCES || err == EPERM ? "permission denied" : std::strerror(err); }

} // namespace

Input::Input(const std::string& path) : Input(path, std::cin) {}

Input::Input(const std::string& path, std::istream& standard_input) {
  if (path.empty() || path == "-") {
    in_ = &standard_input;
    name_ = "<stdin>";
    if (&standard_input != &std::cin) {
      regular_ = true; // a stream in memory is whole from the start
      return;
    }
    struct stat st {};
    const bool known = ::fstat(STDIN_FILENO, &st) == 0;
    if (known && S_ISDIR(st.st_mode)) throw Error(Exit::no_input, "standard input is a directory: expected a file or a pipe");
    regular_ = known && S_ISREG(st.st_mode);
    return;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw Error(Exit::no_input, fmt::format("cannot open '{}': {}", path, errno == ENOENT ? "no such file" : reason(errno)));
  if (S_ISDIR(st.st_mode)) throw Error(Exit::no_input, fmt::format("'{}' is a directory: expected a file", path));
  file_ = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file_) throw Error(Exit::no_input, fmt::format("cannot open '{}': {}", path, reason(errno)));
  in_ = file_.get();
  name_ = path;
  regular_ = S_ISREG(st.st_mode);
}

// a temporary file in `folder` (mkstemp: a fresh name, never someone else's file)
void Output::open_temp(const fs::path& folder, const std::string& stem) {
  // the stem is cut so a name near the file system's limit still leaves room for the suffix
  std::string pattern = (folder / fmt::format(".{}.XXXXXX", stem.substr(0, 40))).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) return; // temp_ stays empty: the caller decides
  ::close(fd);
  temp_ = pattern;
  file_ = std::make_unique<std::ofstream>(temp_, std::ios::binary | std::ios::trunc);
  if (!*file_) {
    std::error_code ec;
    fs::remove(temp_, ec);
    temp_.clear();
    file_.reset();
  }
}

Output::Output(const std::string& path) : Output(path, std::cout) {}

Output::Output(const std::string& path, std::ostream& standard_output) : out_(&standard_output), name_("<stdout>") {
  if (path.empty() || path == "-") return;
  name_ = path;
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  const int stat_errno = errno;
  if (exists && S_ISDIR(st.st_mode)) fail_io(fmt::format("cannot write '{}': it is a directory", path));
  if (exists && (!S_ISREG(st.st_mode) || names_a_descriptor(path))) {
    // a device, FIFO, socket or descriptor: in place, as the run goes
    mode_ = Mode::in_place;
    file_ = std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::app);
    if (!*file_) fail_io(fmt::format("cannot write '{}': {}", path, reason(errno)));
    out_ = file_.get();
    return;
  }
  if (!exists && stat_errno != ENOENT) fail_io(fmt::format("cannot write '{}': {}", path, reason(stat_errno)));
  target_ = follow_links(path);
  const fs::path folder = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  const std::string stem = target_.filename().string();
  existed_ = exists;
  if (exists) {
    if (::access(target_.c_str(), W_OK) != 0) fail_io(fmt::format("cannot write '{}': {}", path, reason(errno)));
    mode_bits_ = st.st_mode & 07777;
    owner_ = st.st_uid;
    group_ = st.st_gid;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode_bits_ = 0666u & ~static_cast<unsigned>(mask);
  }
  if (!exists || st.st_nlink == 1) {
    mode_ = Mode::replace;
    open_temp(folder, stem);
    if (file_) {
      out_ = file_.get();
      return;
    }
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) fail_io(fmt::format("cannot write '{}': the folder does not exist", path));
    if (!exists) fail_io(fmt::format("cannot write '{}': the folder is not writable", path));
    // an existing file in a folder we may not write: staged, then copied in
  }
  mode_ = Mode::copy_in;
  std::error_code ec;
  open_temp(fs::temp_directory_path(ec), "rig-output");
  if (!file_) fail_io(fmt::format("cannot write '{}': no room for a temporary file in {}", path, fs::temp_directory_path(ec).string()));
  out_ = file_.get();
}

Output::~Output() {
  if (file_ && !temp_.empty() && !committed_) {
    file_->close();
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void Output::commit() {
  if (committed_) return;
  if (mode_ == Mode::standard_output) {
    out_->flush();
    if (!*out_) fail_io("cannot write the output");
    committed_ = true;
    return;
  }
  file_->close();
  if (!*file_) fail_io(fmt::format("cannot write '{}'", name_));
  if (mode_ == Mode::replace) {
    // the old file's owner, group and mode (chown first: it clears set-id bits); an owner we
    // may not give is skipped, as cp -p does
    if (existed_ && ::chown(temp_.c_str(), owner_, group_) != 0) (void)!::chown(temp_.c_str(), static_cast<uid_t>(-1), group_);
    if (::chmod(temp_.c_str(), mode_bits_) != 0) fail_io(fmt::format("cannot set the mode of '{}': {}", name_, reason(errno)));
    std::error_code ec;
    fs::rename(temp_, target_, ec);
    if (ec) fail_io(fmt::format("cannot move the output into place at '{}': {}", name_, ec.message()));
  } else if (mode_ == Mode::copy_in) {
    std::ifstream staged(temp_, std::ios::binary);
    std::ofstream into(target_, std::ios::binary | std::ios::trunc);
    if (!into) fail_io(fmt::format("cannot write '{}': {}", name_, reason(errno)));
    if (staged.peek() != std::char_traits<char>::eof()) into << staged.rdbuf();
    into.close();
    if (!into) fail_io(fmt::format("cannot write '{}'", name_));
    std::error_code ec;
    fs::remove(temp_, ec);
  }
  committed_ = true;
}

} // namespace rig::io
