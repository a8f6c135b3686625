// Work over every core: parallelFor runs fn(i) for i in [0, count) on up to `threads` threads
// (0: one per core), each index once, and returns when all are done. What fn(i) writes must not
// overlap another index's; the results do not depend on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace shadelab {

inline int defaultThreads() {
#ifdef __EMSCRIPTEN__
  return 1;  // the page's module is built without threads
#else
  return int(std::max(1u, std::thread::hardware_concurrency()));
#endif
}

template <class Fn>
void parallelFor(size_t count, Fn&& fn, int threads = 0) {
  size_t n = std::min(count, size_t(threads > 0 ? threads : defaultThreads()));
  if (n <= 1) {
    for (size_t i = 0; i < count; ++i) fn(i);
    return;
  }
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < count; i = next++) fn(i);
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

}  // namespace shadelab
