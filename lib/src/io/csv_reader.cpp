#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <istream>

#include <fmt/format.h>

#include "rig/io/csv.hpp"

#include <poll.h>
#include "rig/io/flag_checks.hpp"

namespace rig::io {

namespace {

// a refill takes what the stream has buffered (a few KiB per read), so a larger chunk would
// only be paged in for nothing (1 MiB was 256 page faults per program start); it is not zeroed,
// as a reader made per input (a fuzz target's) would spend its time clearing it
constexpr std::size_t chunk_bytes = 64u << 10;

// the descriptor has bytes to read now (unknown, -1: no)
bool readable_now(int fd) {
  if (fd < 0) return false;
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0 && (p.revents & (POLLIN | POLLHUP)) != 0;
}

// trim blanks and a trailing carriage return around a field
std::string_view trim(std::string_view s, std::size_t& lead) {
  lead = 0;
  while (lead < s.size() && (s[lead] == ' ' || s[lead] == '\t')) ++lead;
  std::size_t end = s.size();
  while (end > lead && (s[end - 1] == ' ' || s[end - 1] == '\t' || s[end - 1] == '\r')) --end;
  return s.substr(lead, end - lead);
}

std::string list_columns(const std::vector<std::string>& columns) {
  // each name clipped, and at most 40 of them, so a message stays a line
  std::string out;
  for (std::size_t i = 0; i < columns.size() && i < 40; ++i) {
    if (!out.empty()) out += ", ";
    out += clip_text(columns[i]);
  }
  if (columns.size() > 40) out += fmt::format(" and {} more", columns.size() - 40);
  return out;
}

} // namespace

CsvReader::CsvReader(std::istream& in, std::string name) : CsvReader(in, std::move(name), Options{}) {}

CsvReader::CsvReader(std::istream& in, std::string name, Options options)
    : in_(in), name_(std::move(name)), options_(options), buffer_(new char[chunk_bytes]) {
  // comments and blank lines up to the header
  std::string_view line;
  if (read_content_line(line)) {
    parse_header(line);
    return;
  }
  fail_data("empty input: expected a header line of column names", Where{name_, line_ == 0 ? 1 : line_, 0});
}

CsvReader::~CsvReader() = default;

// next line of the input, without its newline; false at the end. The view stays valid
// until the next call.
bool CsvReader::read_line(std::string_view& line) {
  if (carry_in_use_) {
    carry_.clear();
    carry_in_use_ = false;
  }
  for (;;) {
    const char* base = buffer_.get();
    const void* nl = std::memchr(base + begin_, '\n', end_ - begin_);
    if (nl != nullptr) {
      const auto pos = static_cast<std::size_t>(static_cast<const char*>(nl) - base);
      ++line_;
      if (carry_.empty()) {
        line = std::string_view(base + begin_, pos - begin_);
      } else {
        carry_.append(base + begin_, pos - begin_);
        line = carry_;
        carry_in_use_ = true;
      }
      begin_ = pos + 1;
      return true;
    }
    // keep the partial line, then refill
    carry_.append(base + begin_, end_ - begin_);
    begin_ = end_ = 0;
    if (eof_) {
      if (carry_.empty()) return false;
      ++line_;
      line = carry_;
      carry_in_use_ = true;
      return true;
    }
    // take what the stream has without waiting for a whole chunk, so rows from a live pipe
    // are handed out as they arrive; block only when nothing at all is there
    std::streambuf* sb = in_.rdbuf();
    std::streamsize avail = sb->in_avail();
    if (avail <= 0) {
      if (wait_hook_ && !readable_now(wait_fd_)) wait_hook_();
      if (sb->sgetc() == std::char_traits<char>::eof()) {
        eof_ = true;
        continue;
      }
      avail = std::max<std::streamsize>(sb->in_avail(), 1);
    }
    end_ = static_cast<std::size_t>(sb->sgetn(buffer_.get(), std::min<std::streamsize>(avail, static_cast<std::streamsize>(chunk_bytes))));
  }
}

void CsvReader::on_wait(std::function<void()> hook, int fd) {
  wait_hook_ = std::move(hook);
  wait_fd_ = fd;
}

void CsvReader::parse_header(std::string_view line) {
  std::size_t start = 0;
  for (;;) {
    // one name: blanks around it, optionally in double quotes ("" inside stands for ")
    std::size_t p = start;
    while (p < line.size() && (line[p] == ' ' || line[p] == '\t')) ++p;
    const std::size_t col = p + 1;
    std::string name;
    std::size_t comma = std::string_view::npos;
    if (p < line.size() && line[p] == '"') {
      std::size_t q = p + 1;
      for (;; ++q) {
        if (q >= line.size()) fail_data("unterminated quote in the header: expected a closing '\"'", Where{name_, line_, col});
        if (line[q] != '"') {
          name += line[q];
        } else if (q + 1 < line.size() && line[q + 1] == '"') {
          name += '"';
          ++q;
        } else {
          break;
        }
      }
      std::size_t after = q + 1;
      while (after < line.size() && (line[after] == ' ' || line[after] == '\t' || line[after] == '\r')) ++after;
      if (after < line.size() && line[after] != ',')
        fail_data("unexpected text after a quoted column name: expected ','", Where{name_, line_, after + 1});
      comma = after < line.size() ? after : std::string_view::npos;
    } else {
      comma = line.find(',', start);
      const std::string_view raw = line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      std::size_t lead = 0;
      name = trim(raw, lead);
    }
    if (name.empty())
      fail_data(fmt::format("empty column name in the header (column {})", columns_.size() + 1), Where{name_, line_, col});
    if (std::find(columns_.begin(), columns_.end(), name) != columns_.end())
      fail_data(fmt::format("column '{}' appears twice in the header", clip_text(name)), Where{name_, line_, col});
    columns_.push_back(std::move(name));
    cell_cols_.push_back(col);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  // a header of numbers is data without a header
  double probe = 0.0;
  const std::string& first = columns_.front();
  const auto r = std::from_chars(first.data(), first.data() + first.size(), probe);
  if (r.ec == std::errc() && r.ptr == first.data() + first.size())
    fail_data(fmt::format("the first line '{}' looks like numbers: expected a header line of column names", clip_text(first)),
              Where{name_, line_, 1});
  values_.assign(columns_.size(), 0.0);
}

// the next line that is neither blank nor a comment; comments are kept as they pass
bool CsvReader::read_content_line(std::string_view& line) {
  while (read_line(line)) {
    // a UTF-8 byte-order mark (as spreadsheets write) is not part of the first name
    if (line_ == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    std::size_t lead = 0;
    const std::string_view t = trim(line, lead);
    if (t.empty()) continue;
    if (t.front() != '#') return true;
    comments_.emplace_back(t);
  }
  return false;
}

bool CsvReader::next() {
  std::string_view line;
  if (!read_content_line(line)) return false;
  parse_row(line);
  return true;
}

void CsvReader::parse_row(std::string_view line) {
  const char* p = line.data();
  const char* const end = p + line.size();
  const std::size_t n = columns_.size();
  for (std::size_t i = 0; i < n; ++i) {
    // skip leading blanks, parse, skip trailing blanks, expect ',' or the end
    const char* cell = p;
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    cell_cols_[i] = static_cast<std::size_t>(p - line.data()) + 1;
    double v = 0.0;
    const bool quoted = p < end && *p == '"'; // a number in quotes, as some exporters write
    if (quoted) ++p;
    if (p + 1 < end && *p == '+' && p[1] != '-') ++p; // from_chars takes no leading '+'
    auto r = std::from_chars(p, end, v);
    if (r.ec == std::errc::result_out_of_range) {
      // from_chars also says so for values that round to 0 or a subnormal: those read as strtod reads them
      const std::string text(p, r.ptr);
      v = std::strtod(text.c_str(), nullptr);
      if (std::isinf(v))
        fail_data(fmt::format("'{}' in column '{}' is out of the range of a double", clip_text(text), clip_text(columns_[i])),
                  Where{name_, line_, cell_cols_[i]});
      r.ec = std::errc();
    }
    if (r.ec != std::errc()) {
      const char* stop = p;
      while (stop < end && *stop != ',') ++stop;
      std::size_t lead = 0;
      const std::string_view text = trim(std::string_view(cell, static_cast<std::size_t>(stop - cell)), lead);
      if (text.empty() || text == "\"\"")
        fail_data(fmt::format("empty cell in column '{}': expected a number", clip_text(columns_[i])), Where{name_, line_, cell_cols_[i]});
      fail_data(fmt::format("'{}' in column '{}' is not a number", clip_text(text), clip_text(columns_[i])), Where{name_, line_, cell_cols_[i]});
    }
    p = r.ptr;
    if (quoted) {
      if (p >= end || *p != '"')
        fail_data(fmt::format("unterminated quote in column '{}': expected a number and a closing '\"'", clip_text(columns_[i])),
                  Where{name_, line_, static_cast<std::size_t>(p - line.data()) + 1});
      ++p;
    }
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    if (!options_.allow_nonfinite && !std::isfinite(v))
      fail_data(fmt::format("{} in column '{}': expected a finite number", std::isnan(v) ? "NaN" : "infinity", clip_text(columns_[i])),
                Where{name_, line_, cell_cols_[i]});
    values_[i] = v;
    if (i + 1 < n) {
      if (p >= end)
        fail_data(fmt::format("row has {} values, expected {} ({})", i + 1, n, list_columns(columns_)),
                  Where{name_, line_, static_cast<std::size_t>(p - line.data()) + 1});
      if (*p != ',')
        fail_data(fmt::format("unexpected text after the number in column '{}': expected ','", clip_text(columns_[i])),
                  Where{name_, line_, static_cast<std::size_t>(p - line.data()) + 1});
      ++p;
    } else if (p < end) {
      if (*p == ',')
        fail_data(fmt::format("row has more than {} values ({})", n, list_columns(columns_)),
                  Where{name_, line_, static_cast<std::size_t>(p - line.data()) + 1});
      fail_data(fmt::format("unexpected text after the number in column '{}'", clip_text(columns_[i])),
                Where{name_, line_, static_cast<std::size_t>(p - line.data()) + 1});
    }
  }
  if (increasing_) {
    const double t = values_[*increasing_];
    if (have_last_ && !(t > last_increasing_))
      fail_data(fmt::format("'{}' is {} after {}: expected it to increase strictly", clip_text(columns_[*increasing_]), t, last_increasing_),
                Where{name_, line_, cell_cols_[*increasing_]});
    last_increasing_ = t;
    have_last_ = true;
  }
}

std::optional<std::size_t> CsvReader::find(std::string_view name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  if (it == columns_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - columns_.begin());
}

std::size_t CsvReader::require(std::string_view name) const {
  if (auto i = find(name)) return *i;
  fail_data(fmt::format("no column '{}' in the input; it has: {}", clip_text(name), list_columns(columns_)), Where{name_});
}

void CsvReader::require_increasing(std::size_t column) { increasing_ = column; }

std::span<const std::string> CsvReader::take_comments() {
  const std::size_t from = comments_taken_;
  comments_taken_ = comments_.size();
  return std::span<const std::string>(comments_).subspan(from);
}

Where CsvReader::where(std::size_t column) const {
  return Where{name_, line_, column < cell_cols_.size() ? cell_cols_[column] : 0};
}

Where CsvReader::where() const { return Where{name_, line_, 0}; }

} // namespace rig::io
