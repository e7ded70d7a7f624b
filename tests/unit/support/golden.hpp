#pragma once
// A program's job called in-process against a golden-file case of tests/cli (tests/cli/README.md):
// the case's command line read for the provenance, its stdin and its expected stdout, compared
// under the case's own rules (tolerance, comments left out) by the runner's code.
#include <filesystem>
#include <string>
#include <vector>

#include "cli/case_file.hpp"
#include "rig/io/streams.hpp"

namespace golden {

//! A case by "program/name" (tests/cli/program/name.case).
inline rig_case::Case load(const std::string& program_and_name) {
  return rig_case::parse_case(std::filesystem::path(RIG_CLI_CASES) / (program_and_name + ".case"));
}

//! The case's folder, which its command calls $CASE_DIR.
inline std::string case_dir(const std::string& program) { return (std::filesystem::path(RIG_CLI_CASES) / program).string(); }

//! The program and arguments of the case's last command (after any "&& "), split at blanks, with
//! $CASE_DIR expanded: the provenance the program wrote. For commands without quotes or pipes.
inline rig::io::Provenance provenance_of(const rig_case::Case& c) {
  std::string line = c.command;
  if (const auto amp = line.rfind("&& "); amp != std::string::npos) line = line.substr(amp + 3);
  while (!line.empty() && (line.back() == '\n' || line.back() == ' ')) line.pop_back();
  std::vector<std::string> words;
  std::string word;
  for (char ch : line + ' ') {
    if (ch != ' ') {
      word += ch;
      continue;
    }
    if (word.empty()) continue;
    if (word.rfind("$CASE_DIR", 0) == 0) word = case_dir(words.empty() ? word : words.front()) + word.substr(9);
    words.push_back(word);
    word.clear();
  }
  rig::io::Provenance p;
  p.program = words.front();
  p.args.assign(words.begin() + 1, words.end());
  return p;
}

//! The expected stdout: the case's block or its stdout-file.
inline std::string expected_stdout(const rig_case::Case& c) {
  return c.stdout_file ? rig_case::read_file(*c.stdout_file) : c.stdout_text.value_or("");
}

//! "" when `got` matches the case's expected stdout under its rules, else the first difference.
inline std::string difference(const std::string& got, const rig_case::Case& c) { return rig_case::compare(got, expected_stdout(c), c); }

} // namespace golden
