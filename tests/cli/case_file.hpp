#pragma once
// A golden-file case (README.md): its file read into a Case, and stdout compared with the
// expected text under the case's rules. Shared by rig-cli-test and the unit tests that call a
// program's job in-process against the same golden files.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace rig_case {

namespace fs = std::filesystem;

struct Case {
  std::string command;
  int exit_status = 0;
  std::optional<std::string> stderr_pattern;
  std::optional<double> tolerance;
  bool ignore_comments = false;
  std::string stdin_text;
  std::optional<std::string> stdout_text;
  std::optional<fs::path> stdout_file;
  std::vector<std::string> checks;
};

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read {}", p.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

[[noreturn]] inline void bad_case(const fs::path& file, int line, const std::string& what) {
  throw std::runtime_error(fmt::format("{}:{}: {}", file.string(), line, what));
}

// key: value lines; a value "<<END" takes the following lines up to a line "END"
inline Case parse_case(const fs::path& file) {
  std::istringstream in(read_file(file));
  Case c;
  std::string line;
  int n = 0;
  const fs::path dir = file.parent_path();
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) bad_case(file, n, "expected 'key: value'");
    const std::string key = line.substr(0, colon);
    std::string value = line.substr(colon + 1);
    if (!value.empty() && value[0] == ' ') value.erase(0, 1);
    if (value.rfind("<<", 0) == 0) {
      const std::string end = value.substr(2);
      std::string block, l;
      bool closed = false;
      while (std::getline(in, l)) {
        ++n;
        if (l == end) {
          closed = true;
          break;
        }
        block += l + "\n";
      }
      if (!closed) bad_case(file, n, fmt::format("block not closed by a line '{}'", end));
      value = block;
    }
    if (key == "command") c.command = value;
    else if (key == "exit") c.exit_status = std::stoi(value);
    else if (key == "stderr") c.stderr_pattern = value;
    else if (key == "tolerance") c.tolerance = std::stod(value);
    else if (key == "ignore-comments") c.ignore_comments = (value == "yes" || value == "true");
    else if (key == "stdin") c.stdin_text = value;
    else if (key == "stdin-file") c.stdin_text = read_file(dir / value);
    else if (key == "stdout") c.stdout_text = value;
    else if (key == "stdout-file") c.stdout_file = dir / value;
    else if (key == "check") c.checks.push_back(value);
    else bad_case(file, n, fmt::format("unknown key '{}'", key));
  }
  if (c.command.empty()) bad_case(file, n, "no 'command:'");
  return c;
}

inline std::vector<std::string> split_lines(const std::string& text, bool drop_comments) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) {
    if (drop_comments && !l.empty() && l[0] == '#') continue;
    out.push_back(l);
  }
  return out;
}

inline std::vector<std::string> split_tokens(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == ',' || ch == ' ' || ch == '\t') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

inline bool as_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// compares stdout with the expected text; returns "" or a description of the first difference
inline std::string compare(const std::string& got, const std::string& want, const Case& c) {
  const auto g = split_lines(got, c.ignore_comments);
  const auto w = split_lines(want, c.ignore_comments);
  for (std::size_t i = 0; i < std::max(g.size(), w.size()); ++i) {
    if (i >= g.size()) return fmt::format("output ends at line {}; expected:\n  {}", i + 1, w[i]);
    if (i >= w.size()) return fmt::format("output has extra line {}:\n  {}", i + 1, g[i]);
    if (g[i] == w[i]) continue;
    if (!c.tolerance) return fmt::format("line {} differs:\n  got:      {}\n  expected: {}", i + 1, g[i], w[i]);
    const auto gt = split_tokens(g[i]);
    const auto wt = split_tokens(w[i]);
    if (gt.size() != wt.size())
      return fmt::format("line {} has {} fields, expected {}:\n  got:      {}\n  expected: {}", i + 1, gt.size(), wt.size(), g[i], w[i]);
    for (std::size_t k = 0; k < gt.size(); ++k) {
      double a = 0, b = 0;
      if (gt[k] == wt[k]) continue;
      if (as_number(gt[k], a) && as_number(wt[k], b)) {
        if (std::fabs(a - b) <= *c.tolerance * std::max(1.0, std::fabs(b))) continue;
        return fmt::format("line {} field {}: {} differs from {} by {:g} (tolerance {:g}):\n  got:      {}\n  expected: {}", i + 1,
                           k + 1, a, b, std::fabs(a - b), *c.tolerance, g[i], w[i]);
      }
      return fmt::format("line {} field {}: '{}', expected '{}'", i + 1, k + 1, gt[k], wt[k]);
    }
  }
  return {};
}

} // namespace rig_case
