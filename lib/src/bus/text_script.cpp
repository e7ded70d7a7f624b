// Reading bus-send's text scripts: each line split into words with their columns, checked
// whole before a byte goes to the board.
#include "rig/bus/text_script.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "rig/bus/airsat_text.hpp"
#include "rig/bus/board_commands.hpp"
#include "rig/bus/board_target.hpp"
#include "rig/io/error.hpp"

namespace rig::bus {

namespace {

struct Word {
  std::string text;
  std::size_t col; // from 1
};

// the blanks between words: a carriage return (a CRLF file's, or a stray one) is one, so no word
// ever holds it (a value with one could never match what the board says)
constexpr const char* blanks = " \t\r";
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::vector<Word> words_of(const std::string& line) {
  std::vector<Word> words;
  std::size_t i = 0;
  while (i < line.size()) {
    if (is_blank(line[i])) {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    words.push_back({line.substr(start, i - start), start + 1});
  }
  return words;
}

class LineReader {
 public:
  LineReader(const std::string& name, std::size_t line, std::vector<Word> words, std::size_t end_col)
      : name_(name), line_(line), words_(std::move(words)), end_col_(end_col) {}

  [[noreturn]] void fail_at(std::size_t col, const std::string& what) const { fail_data(what, Where{name_, line_, col}); }
  [[nodiscard]] std::size_t size() const { return words_.size(); }
  [[nodiscard]] const Word& at(std::size_t i) const { return words_[i]; }
  [[nodiscard]] std::size_t col_after_last() const { return end_col_; }
  [[nodiscard]] bool script_on_stdin() const { return name_ == "-" || name_ == "<stdin>"; }

  // word i as a finite number >= 0 (of seconds, a tolerance), else an error naming `what`
  [[nodiscard]] double non_negative(std::size_t i, const char* what) const {
    if (i >= words_.size()) fail_at(end_col_, fmt::format("missing {} (a number >= 0)", what));
    const std::string& t = words_[i].text;
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v) || v < 0)
      fail_at(words_[i].col, fmt::format("{} is '{}': expected a number >= 0", what, t));
    return v;
  }

 private:
  const std::string& name_;
  std::size_t line_;
  std::vector<Word> words_;
  std::size_t end_col_;
};

constexpr double longest_wait_s = 3600; // a script's wait or window: never endless

void parse_expect(const LineReader& r, ScriptStep& step, bool boards) {
  const char* form = boards ? "expect takes BOARD FIELD VALUE [±TOL] [within S]" : "expect takes FIELD VALUE [±TOL] [within S]";
  const std::size_t first = boards ? 2 : 1; // the field's word
  if (r.size() < first + 2) r.fail_at(r.col_after_last(), form);
  step.kind = ScriptStep::Kind::expect;
  if (boards) {
    step.board = r.at(1).text;
    try {
      if (board_targets(step.board).size() != 1) r.fail_at(r.at(1).col, fmt::format("'{}' names several boards: expect asks one", step.board));
    } catch (const Error& e) {
      if (e.code() != Exit::usage) throw;
      r.fail_at(r.at(1).col, e.what());
    }
  }
  step.field = r.at(first).text;
  step.value = r.at(first + 1).text;
  if (boards) {
    try {
      check_expect_field(step.board, step.field);
    } catch (const Error& e) {
      if (e.code() != Exit::usage) throw;
      r.fail_at(r.at(first).col, e.what());
    }
  }
  std::size_t i = first + 2;
  // an optional tolerance: ±TOL or +-TOL, the value then a number
  if (i < r.size() && (r.at(i).text.rfind("±", 0) == 0 || r.at(i).text.rfind("+-", 0) == 0)) {
    const std::string& t = r.at(i).text;
    const std::size_t prefix = t.rfind("±", 0) == 0 ? std::string("±").size() : 2;
    const std::string tol = t.substr(prefix);
    char* end = nullptr;
    const double v = std::strtod(tol.c_str(), &end);
    if (tol.empty() || end != tol.c_str() + tol.size() || !std::isfinite(v) || v < 0)
      r.fail_at(r.at(i).col, fmt::format("tolerance is '{}': expected ±TOL with TOL a number >= 0", t));
    const std::string& value = step.value;
    char* vend = nullptr;
    const double num = std::strtod(value.c_str(), &vend);
    if (vend != value.c_str() + value.size() || !std::isfinite(num))
      r.fail_at(r.at(first + 1).col, fmt::format("value is '{}': a tolerance needs a number", value));
    step.tolerance = v;
    ++i;
  }
  if (i < r.size() && r.at(i).text == "within") {
    step.within_s = r.non_negative(i + 1, "within's seconds");
    if (*step.within_s > longest_wait_s) r.fail_at(r.at(i + 1).col, fmt::format("within {} s: at most {} s", *step.within_s, longest_wait_s));
    i += 2;
  }
  if (i < r.size()) r.fail_at(r.at(i).col, fmt::format("unexpected '{}': {}", r.at(i).text, form));
}

// a board command's line (ping leg2.joint1, param get 'leg*.joint0.kp', ...), or an expect of a
// board's field (expect leg2.joint1 state running)
bool is_board_line(const std::vector<Word>& words) {
  const std::string& head = words.front().text;
  if (head == "expect") {
    if (words.size() < 4) return false;
    const std::string& b = words[1].text;
    return b == "main" || (b.rfind("leg", 0) == 0 && b.find(".joint") != std::string::npos);
  }
  return (head == "reset" && words.size() > 1) || (head != "reset" && is_board_command(head));
}

// a board command's arguments checked as bus-send's command line checks them, at the line
void parse_board_command(const LineReader& r, ScriptStep& step) {
  step.command = r.at(0).text;
  for (std::size_t i = 1; i < r.size(); ++i) step.args.push_back(r.at(i).text);
  BusSendOptions o;
  o.command = step.command;
  o.args = step.args;
  if (o.command == "record") r.fail_at(r.at(0).col, "record: not in a script (it runs until its --duration)");
  if (o.command == "stream" && (o.args.empty() || o.args.back() == "-" || (o.args.size() == 1 && (o.args[0] == "twist" || o.args[0] == "joints"))) &&
      r.script_on_stdin())
    r.fail_at(r.at(0).col, "stream from standard input in a script read from standard input: expected the table's file");
  try {
    check_board_command(o);
  } catch (const Error& e) {
    if (e.code() != Exit::usage) throw;
    // at the argument the message quotes, else at the command
    const std::string what = e.what();
    std::size_t col = r.at(0).col;
    for (std::size_t i = 1; i < r.size(); ++i)
      if (what.find("'" + r.at(i).text + "'") != std::string::npos) {
        col = r.at(i).col;
        break;
      }
    r.fail_at(col, what);
  }
}

} // namespace

Script read_script(std::istream& in, const std::string& name) {
  Script script;
  script.name = name;
  // the lines first: one board command makes it a script of board commands
  std::vector<std::pair<std::size_t, std::string>> lines;
  std::string raw;
  for (std::size_t n = 1; std::getline(in, raw); ++n) {
    // the comment is no part of the step, nor are the blanks around it
    std::string line = raw.substr(0, raw.find('#'));
    const auto words = words_of(line);
    if (words.empty()) continue;
    if (is_board_line(words)) script.boards = true;
    lines.emplace_back(n, std::move(line));
  }
  if (in.bad()) fail_io(fmt::format("{}: read failed", name));
  for (const auto& [n, line] : lines) {
    auto words = words_of(line);
    const std::size_t end_col = line.find_last_not_of(blanks) + 2;
    const LineReader r(script.name, n, words, end_col);
    ScriptStep step;
    step.line = n;
    step.text = line.substr(words.front().col - 1, end_col - words.front().col);
    const std::string& head = words.front().text;
    if (script.boards && head != "expect" && is_board_line(words)) {
      parse_board_command(r, step);
    } else if (script.boards && is_airsat_command(head)) {
      r.fail_at(words.front().col, fmt::format("'{}' is an Airsat text command, in a script of board commands: expected a board command, "
                                                "wait or expect",
                                                head));
    } else if (is_airsat_command(head)) {
      if (words.size() > 1) r.fail_at(words[1].col, fmt::format("unexpected '{}': {} takes no argument", words[1].text, head));
      step.command = head;
    } else if (head == "wait") {
      step.kind = ScriptStep::Kind::wait;
      step.wait_s = r.non_negative(1, "wait's seconds");
      if (step.wait_s > longest_wait_s) r.fail_at(words[1].col, fmt::format("wait {} s: at most {} s", step.wait_s, longest_wait_s));
      if (words.size() > 2) r.fail_at(words[2].col, fmt::format("unexpected '{}': wait takes one number of seconds", words[2].text));
    } else if (head == "expect") {
      parse_expect(r, step, script.boards);
    } else {
      r.fail_at(words.front().col,
                fmt::format("unknown step '{}': expected start, stop, reset, state, wait or expect, or a board command (ping, param, ...)", head));
    }
    script.steps.push_back(std::move(step));
  }
  return script;
}

} // namespace rig::bus
