#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <ostream>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <fmt/format.h>

#include "rig/io/csv.hpp"
#include "rig/io/number_text.hpp"

namespace rig::io {

namespace {

constexpr std::size_t stream_chunk_bytes = 1u << 20;
// a table gets the formatting thread once it has this many rows (small ones never start it),
// hands it rows in batches of this many, and waits when this many batches are queued
constexpr std::size_t thread_after_rows = 4096, batch_rows = 1024, max_queued_batches = 8;

// The held output is written once, front to back: with 4 KiB pages every 4 KiB of a table costs
// a page fault (1800 of them for sim-run's 7 MB log, a third of its run time on a VM). Large
// buffers are therefore aligned to 2 MiB and marked for transparent huge pages, which makes that
// a handful of faults. Only a hint: where THP is off nothing changes.
template <typename T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t huge = std::size_t{2} << 20;
  HugePageAllocator() = default;
  template <typename U>
  explicit HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge) return std::allocator<T>().allocate(n);
    void* p = std::aligned_alloc(huge, (bytes + huge - 1) / huge * huge);
    if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, (bytes + huge - 1) / huge * huge, MADV_HUGEPAGE);
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < huge) std::allocator<T>().deallocate(p, n);
    else std::free(p);
  }
  bool operator==(const HugePageAllocator&) const { return true; }
};

// Rows handed to the formatting thread: their numbers, one after another, and each row's size.
struct RowBatch {
  std::vector<double> values;
  std::vector<std::uint32_t> sizes;
};

} // namespace

// The text (held, then streamed) and, on a large table, a second thread that formats rows while
// the program computes the next ones: formatting the numbers is most of the work of a table
// program (kin-solve, sim-run's log), and a machine has a second core. The worker owns `text`
// and the stream while it runs; the program's thread only fills batches, and touches the text
// again after drain(), which waits until the worker is idle (the mutex orders the two).
// What each thread writes often sits on cache lines of its own (the text's size, written for
// every number by the worker; the batch, written for every row by the program), or the two
// cores would trade those lines back and forth on every row.
struct alignas(64) CsvWriter::Buffer {
  fmt::basic_memory_buffer<char, fmt::inline_buffer_size, HugePageAllocator<char>> text;
  alignas(64) std::thread worker;
  std::mutex m;
  std::condition_variable to_worker, to_program;
  std::deque<RowBatch> queue;
  std::vector<RowBatch> spare; // formatted batches, for reuse
  bool busy = false, stop = false;
  std::exception_ptr error;
  alignas(64) RowBatch batch; // being filled by the program
};

namespace {

// one number at out: shortest round trip, or `precision` significant digits
template <typename Out>
Out format_number(Out out, double value, int precision) {
  if (precision > 0) {
    if (value == 0.0) value = 0.0; // print -0 as 0
    return fmt::format_to(out, "{:.{}g}", value, precision);
  }
  char text[max_number_chars];
  const char* end = write_shortest(text, value);
  return std::copy(static_cast<const char*>(text), end, out);
}
} // namespace

void append_number(std::string& out, double value, int precision) {
  format_number(std::back_inserter(out), value, precision);
}

CsvWriter::CsvWriter(std::ostream& out) : CsvWriter(out, Options{}) {}

CsvWriter::CsvWriter(std::ostream& out, Options options)
    : out_(out), options_(options), buf_(std::make_unique<Buffer>()) {
  // room for what is held, so the buffer is not copied as it grows (pages are touched as used);
  // a small hold reserves only that, and grows once to a stream chunk if the table outgrows it
  buf_->text.reserve(std::min(options.hold_bytes, std::size_t{64u << 20}) + (64u << 10));
}

CsvWriter::~CsvWriter() {
  // a run that throws: stop the worker and discard what is queued, then the spilled part
  if (buf_->worker.joinable()) {
    {
      const std::lock_guard lock(buf_->m);
      buf_->stop = true;
      buf_->queue.clear();
    }
    buf_->to_worker.notify_one();
    buf_->worker.join();
  }
  if (spill_ != nullptr) std::fclose(spill_); // a tmpfile: removed as it closes
}

void CsvWriter::comment(std::string_view text) {
  drain();
  auto out = std::back_inserter(buf_->text);
  if (text.empty() || text.front() != '#') fmt::format_to(out, "# ");
  fmt::format_to(out, "{}\n", text);
}

void CsvWriter::comments(std::span<const std::string> received, const Provenance& provenance) {
  for (const auto& c : received) comment(c);
  comment(provenance.comment());
}

void CsvWriter::header(std::span<const std::string> names) {
  drain();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i != 0) buf_->text.push_back(',');
    append_name(names[i]);
    if (names[i] == "t") t_column_ = i;
  }
  buf_->text.push_back('\n');
  columns_ = names.size();
}

void CsvWriter::header(std::initializer_list<std::string_view> names) {
  const std::vector<std::string> copy(names.begin(), names.end());
  header(std::span<const std::string>(copy));
}

// the blanks the reader trims around a plain name
static bool is_blank(char c) { return c == ' ' || c == '\t'; }

// a column name, in double quotes when it holds a comma, a quote or surrounding blanks (spaces or
// tabs), or when it begins with a UTF-8 byte-order mark (which the reader drops from the start of
// a file)
void CsvWriter::append_name(std::string_view name) {
  auto out = std::back_inserter(buf_->text);
  const bool plain = name.find_first_of(",\"\r\n") == std::string_view::npos && !name.empty() &&
                     !is_blank(name.front()) && !is_blank(name.back()) && name.front() != '#' &&
                     !name.starts_with("\xEF\xBB\xBF");
  if (plain) {
    fmt::format_to(out, "{}", name);
    return;
  }
  buf_->text.push_back('"');
  for (char c : name) {
    if (c == '"') buf_->text.push_back('"');
    buf_->text.push_back(c);
  }
  buf_->text.push_back('"');
}

void CsvWriter::row(std::span<const double> values) {
  ++rows_;
  if (buf_->worker.joinable()) {
    RowBatch& b = buf_->batch;
    b.values.insert(b.values.end(), values.begin(), values.end());
    b.sizes.push_back(static_cast<std::uint32_t>(values.size()));
    if (b.sizes.size() >= batch_rows) submit();
    return;
  }
  format_row(values);
  maybe_flush();
  if (rows_ == thread_after_rows && !options_.flush_each_row && std::thread::hardware_concurrency() > 1) start_worker();
}

void CsvWriter::format_row(std::span<const double> values) {
  auto& text = buf_->text;
  if (options_.precision == 0) {
    // room for the whole row, then each number straight into it through a plain pointer
    const std::size_t at = text.size();
    text.resize(at + values.size() * (max_number_chars + 1) + 1);
    char* const begin = text.data() + at;
    char* p = begin;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i != 0) *p++ = ',';
      p = write_shortest(p, values[i]);
    }
    *p++ = '\n';
    text.resize(at + static_cast<std::size_t>(p - begin));
  } else {
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i != 0) text.push_back(',');
      if (i == t_column_) format_time(values[i]);
      else format_number(fmt::appender(text), values[i], options_.precision);
    }
    text.push_back('\n');
  }
}

// `t` with --precision: at least that many digits, and more where fewer would not read back
// strictly above the previous row's printed t, or would read back above this row's t (so that
// rounding up cannot overtake a later row, whatever the steps); the shortest text that reads
// back exactly always qualifies
void CsvWriter::format_time(double t) {
  char text[max_number_chars + 8];
  const char* end = nullptr;
  double back = t;
  for (int digits = options_.precision; digits < 17 && end == nullptr; ++digits) {
    const auto r = fmt::format_to_n(text, sizeof text - 1, "{:.{}g}", t == 0.0 ? 0.0 : t, digits);
    *r.out = '\0';
    back = std::strtod(text, nullptr);
    if ((!have_last_t_ || back > last_t_) && back <= t) end = r.out;
  }
  if (end == nullptr) {
    end = write_shortest(text, t);
    back = t;
  }
  last_t_ = back;
  have_last_t_ = true;
  buf_->text.append(static_cast<const char*>(text), end);
}

void CsvWriter::start_worker() {
  Buffer& b = *buf_;
  b.worker = std::thread([&b, this] {
    std::unique_lock lock(b.m);
    for (;;) {
      b.to_worker.wait(lock, [&] { return b.stop || !b.queue.empty(); });
      if (b.queue.empty()) return; // stopped, nothing left
      RowBatch batch = std::move(b.queue.front());
      b.queue.pop_front();
      b.busy = true;
      lock.unlock();
      try {
        std::size_t at = 0;
        for (const std::uint32_t n : batch.sizes) {
          format_row(std::span<const double>(batch.values.data() + at, n));
          at += n;
          maybe_flush();
        }
      } catch (...) {
        lock.lock();
        if (!b.error) b.error = std::current_exception();
        b.queue.clear();
        lock.unlock();
      }
      batch.values.clear();
      batch.sizes.clear();
      lock.lock();
      b.spare.push_back(std::move(batch));
      b.busy = false;
      b.to_program.notify_one();
    }
  });
}

// hands the filled batch to the worker, waiting while too many are queued
void CsvWriter::submit() {
  Buffer& b = *buf_;
  std::unique_lock lock(b.m);
  b.to_program.wait(lock, [&] { return b.error || b.queue.size() < max_queued_batches; });
  if (b.error) std::rethrow_exception(b.error);
  b.queue.push_back(std::move(b.batch));
  if (!b.spare.empty()) {
    b.batch = std::move(b.spare.back());
    b.spare.pop_back();
  } else {
    b.batch = RowBatch{};
    b.batch.values.reserve(b.queue.back().values.size());
    b.batch.sizes.reserve(batch_rows);
  }
  lock.unlock();
  b.to_worker.notify_one();
}

// waits until every row handed over is formatted (and rethrows the worker's error)
void CsvWriter::drain() {
  Buffer& b = *buf_;
  if (!b.worker.joinable()) return;
  if (!b.batch.sizes.empty()) submit();
  std::unique_lock lock(b.m);
  b.to_program.wait(lock, [&] { return b.error || (b.queue.empty() && !b.busy); });
  if (b.error) std::rethrow_exception(b.error);
}

// stream once the held output is large (or always, for interactive pipes)
void CsvWriter::maybe_flush() {
  const std::size_t limit = streaming_ ? stream_chunk_bytes : options_.hold_bytes;
  if ((options_.flush_each_row && !options_.hold_all) || buf_->text.size() >= limit) {
    streaming_ = true;
    write_out();
    if (options_.flush_each_row && !options_.hold_all) out_.flush();
  }
}

void CsvWriter::write_out() {
  if (options_.hold_all) {
    if (spill_ == nullptr && (spill_ = std::tmpfile()) == nullptr) fail_io("cannot hold the output: no temporary file");
    if (std::fwrite(buf_->text.data(), 1, buf_->text.size(), spill_) != buf_->text.size())
      fail_io("cannot hold the output: the temporary folder is full");
    buf_->text.clear();
    return;
  }
  out_.write(buf_->text.data(), static_cast<std::streamsize>(buf_->text.size()));
  buf_->text.clear();
  if (!out_) fail_io("cannot write the output");
}

// hold_all: the spilled part of the table, front to back, before what is still in memory
void CsvWriter::write_spill() {
  if (spill_ == nullptr) return;
  if (std::fflush(spill_) != 0 || std::fseek(spill_, 0, SEEK_SET) != 0) fail_io("cannot read back the held output");
  std::vector<char> chunk(stream_chunk_bytes);
  for (;;) {
    const std::size_t n = std::fread(chunk.data(), 1, chunk.size(), spill_);
    if (n == 0) break;
    out_.write(chunk.data(), static_cast<std::streamsize>(n));
    if (!out_) fail_io("cannot write the output");
  }
  if (std::ferror(spill_) != 0) fail_io("cannot read back the held output");
  std::fclose(spill_);
  spill_ = nullptr;
}

void CsvWriter::flush_pending() {
  if (options_.hold_all) return;
  drain();
  streaming_ = true;
  write_out();
  out_.flush();
  if (!out_) fail_io("cannot write the output");
}

void CsvWriter::finish() {
  drain();
  if (buf_->worker.joinable()) {
    {
      const std::lock_guard lock(buf_->m);
      buf_->stop = true;
    }
    buf_->to_worker.notify_one();
    buf_->worker.join();
  }
  write_spill();
  options_.hold_all = false;
  write_out();
  out_.flush();
  if (!out_) fail_io("cannot write the output");
}

} // namespace rig::io
