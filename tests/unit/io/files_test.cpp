#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "rig/io/error.hpp"
#include "rig/io/files.hpp"

namespace io = rig::io;
namespace fs = std::filesystem;

namespace {
// a fresh scratch folder, removed at the end of the test
struct Scratch {
  fs::path dir;
  Scratch() {
    std::string pattern = (fs::temp_directory_path() / "rig-files-XXXXXX").string();
    dir = ::mkdtemp(pattern.data());
  }
  ~Scratch() { fs::remove_all(dir); }
  [[nodiscard]] std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

void write_and_commit(const fs::path& p, const std::string& text) {
  io::Output out(p.string());
  out.stream() << text;
  out.commit();
}
} // namespace

TEST_CASE("output: a regular file is replaced whole, with its mode, and a failed run leaves it") {
  Scratch s;
  const fs::path f = s.dir / "out.csv";
  spit(f, "old\n");
  ::chmod(f.c_str(), 0640);
  struct stat before {};
  ::stat(f.c_str(), &before);
  {
    io::Output out(f.string());
    out.stream() << "partial";
  } // no commit: a run that failed
  CHECK(slurp(f) == "old\n");
  CHECK(s.entries() == 1); // no temporary file left behind
  write_and_commit(f, "new\n");
  CHECK(slurp(f) == "new\n");
  struct stat after {};
  ::stat(f.c_str(), &after);
  CHECK((after.st_mode & 07777) == 0640);
  CHECK(after.st_uid == before.st_uid);
  CHECK(after.st_gid == before.st_gid);
  CHECK(after.st_ino != before.st_ino); // renamed onto it: all or nothing
  CHECK(s.entries() == 1);
}

TEST_CASE("output: a file with several hard links is written in place; the links stay") {
  Scratch s;
  const fs::path a = s.dir / "a.csv", b = s.dir / "b.csv";
  spit(a, "old\n");
  fs::create_hard_link(a, b);
  {
    io::Output out(a.string());
    out.stream() << "partial";
  }
  CHECK(slurp(b) == "old\n");
  write_and_commit(a, "new\n");
  CHECK(slurp(b) == "new\n");
  CHECK(fs::hard_link_count(a) == 2);
  CHECK(s.entries() == 2);
}

TEST_CASE("output: through a symlink the target is replaced and the link stays") {
  Scratch s;
  fs::create_directory(s.dir / "real");
  const fs::path target = s.dir / "real" / "run.csv", link = s.dir / "link.csv";
  spit(target, "old\n");
  fs::create_symlink(fs::path("real") / "run.csv", link);
  write_and_commit(link, "new\n");
  CHECK(fs::is_symlink(link));
  CHECK(slurp(target) == "new\n");
  // a dangling link: its target is created
  const fs::path dangling = s.dir / "dangling.csv";
  fs::create_symlink(fs::path("real") / "fresh.csv", dangling);
  write_and_commit(dangling, "fresh\n");
  CHECK(fs::is_symlink(dangling));
  CHECK(slurp(s.dir / "real" / "fresh.csv") == "fresh\n");
}

TEST_CASE("output: a FIFO is written in place and stays a FIFO") {
  Scratch s;
  const fs::path fifo = s.dir / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const pid_t reader = ::fork();
  if (reader == 0) {
    // the child reads the FIFO into a file and leaves
    std::ifstream in(fifo, std::ios::binary);
    std::ofstream(s.dir / "got.txt", std::ios::binary) << in.rdbuf();
    ::_exit(0);
  }
  write_and_commit(fifo, "through the pipe\n");
  int status = 0;
  ::waitpid(reader, &status, 0);
  CHECK(fs::is_fifo(fifo));
  CHECK(slurp(s.dir / "got.txt") == "through the pipe\n");
}

TEST_CASE("output: a directory, or a folder that does not exist, is an I/O error before any work") {
  Scratch s;
  try {
    io::Output out(s.dir.string());
    FAIL("a directory was accepted");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::io);
    CHECK(e.message().find("it is a directory") != std::string::npos);
  }
  try {
    io::Output out((s.dir / "no" / "such.csv").string());
    FAIL("a missing folder was accepted");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::io);
    CHECK(e.message().find("the folder does not exist") != std::string::npos);
  }
}

TEST_CASE("input: a directory or a missing file is refused before reading (exit 66)") {
  Scratch s;
  for (const auto& [path, why] : {std::pair{s.dir.string(), std::string("is a directory: expected a file")},
                                  std::pair{(s.dir / "none.csv").string(), std::string("no such file")}}) {
    try {
      io::Input in(path);
      FAIL("accepted " << path);
    } catch (const rig::Error& e) {
      CHECK(e.code() == rig::Exit::no_input);
      CHECK(e.message().find(why) != std::string::npos);
    }
  }
  spit(s.dir / "t.csv", "t\n0\n");
  CHECK(io::Input((s.dir / "t.csv").string()).is_regular_file());
}

TEST_CASE("output: a file appears only when committed") {
  const fs::path dir = fs::temp_directory_path() / "rig-files-test-output";
  fs::create_directories(dir);
  const fs::path target = dir / "out.txt";
  fs::remove(target);
  {
    io::Output out(target.string());
    out.stream() << "partial";
  }
  CHECK_FALSE(fs::exists(target));
  CHECK(fs::is_empty(dir));
  {
    io::Output out(target.string());
    out.stream() << "whole";
    out.commit();
  }
  std::ifstream in(target);
  std::string s;
  in >> s;
  CHECK(s == "whole");
  fs::remove_all(dir);
}

TEST_CASE("output: an unwritable folder is an I/O error") {
  try {
    io::Output out("/nonexistent-folder/x.csv");
    FAIL("no error");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::io);
  }
}

TEST_CASE("input and output: \"-\" is the stream the job is given") {
  std::istringstream in("t\n0\n");
  io::Input input("-", in);
  CHECK(&input.stream() == &in);
  CHECK(input.name() == "<stdin>");
  CHECK(input.is_regular_file()); // in memory: whole from the start
  std::ostringstream out;
  io::Output output("-", out);
  CHECK(output.is_stdout());
  output.stream() << "whole";
  output.commit();
  CHECK(out.str() == "whole");
}
