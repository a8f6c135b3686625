// Timing: a wall clock, summaries of samples (median and spread, robust to the odd slow frame) and the
// calling thread's CPU time.
#pragma once

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace shadelab {

using Clock = std::chrono::steady_clock;

// Wall time since t, in ms.
inline double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

struct Spread {
  double median = 0, p10 = 0, p90 = 0, min = 0, max = 0;
};

// Percentiles by linear interpolation between the sorted samples; empty input gives zeros.
inline Spread summarize(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    double i = q * double(v.size() - 1);
    size_t lo = size_t(std::floor(i)), hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (i - double(lo));
  };
  return {at(0.5), at(0.1), at(0.9), v.front(), v.back()};
}

// This thread's CPU time in ms: our code and whatever the driver does on the calling thread
// (llvmpipe shades vertices and bins there, and rasterizes on its own threads).
inline double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

}  // namespace shadelab
