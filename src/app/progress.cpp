// The progress bar: "\r<what> [#####.....] 12/120" on a terminal's stderr.
#include "app/progress.h"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace shadelab {

Progress::Progress(std::string what, int total)
    : what_(std::move(what)), total_(isatty(STDERR_FILENO) ? total : 0) {}

void Progress::step(int finished) {
  if (total_ <= 0) return;
  auto now = std::chrono::steady_clock::now();
  if (finished < total_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  constexpr int kWidth = 30;
  int filled = finished * kWidth / total_;
  fmt::print(stderr, "\r{} [{}{}] {}/{}", what_, std::string(size_t(filled), '#'),
             std::string(size_t(kWidth - filled), '.'), finished, total_);
  std::fflush(stderr);
  shown_ = true;
}

void Progress::done() {
  if (!shown_) return;
  fmt::print(stderr, "\r{}\r", std::string(what_.size() + 48, ' '));
  std::fflush(stderr);
  shown_ = false;
}

}  // namespace shadelab
