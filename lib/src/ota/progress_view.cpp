// ota-push's progress on a terminal (rig/ota/progress_view.hpp).
#include "rig/ota/progress_view.hpp"

#include <fmt/format.h>

namespace rig::ota {

std::string progress_line(const ProgressRow& r) {
  constexpr int width = 24;
  const double done = r.total > 0 ? static_cast<double>(r.have) / static_cast<double>(r.total) : 0;
  const int filled = static_cast<int>(done * width);
  const std::string bar = std::string(static_cast<std::size_t>(filled), '#') + std::string(static_cast<std::size_t>(width - filled), '.');
  const double rate = r.seconds > 0 ? static_cast<double>(r.have) / r.seconds / 1000 : 0;
  return fmt::format("{:<12} {:<10} [{}] {:3.0f}%  {:6.1f} kB/s", r.name, r.stage, bar, 100 * done, rate);
}

void ProgressView::draw(const std::vector<ProgressRow>& rows, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  // back over the last drawing, then every row cleared and written again
  if (drawn_ > 0) err_ << fmt::format("\x1b[{}A", drawn_);
  for (const ProgressRow& r : rows) err_ << "\r\x1b[2K" << progress_line(r) << '\n';
  drawn_ = rows.size();
  err_.flush();
}

} // namespace rig::ota
