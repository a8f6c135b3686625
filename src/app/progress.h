// A progress bar on stderr for long runs (`render --frames`, `grade`), drawn only where stderr is
// a terminal: a log or a pipe gets none.
#pragma once

#include <chrono>
#include <string>

namespace shadelab {

class Progress {
 public:
  // `total` steps; 0: no bar.
  Progress(std::string what, int total);
  ~Progress() { done(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // `finished` of the steps done: redrawn at most ten times a second, and at the last.
  void step(int finished);
  // The bar's line cleared, so that what follows starts on a clean line.
  void done();

 private:
  std::string what_;
  int total_ = 0;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace shadelab
