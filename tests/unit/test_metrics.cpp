// Image metrics: FLIP on pairs whose answer the paper's formulas give, PSNR and SSIM.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/vec3.hpp>

#include <atomic>
#include <vector>

#include "base/color.h"
#include "base/parallel.h"
#include "base/pcg.h"
#include "compare/metrics.h"

namespace shadelab {
namespace {

Image8 flat(uint8_t r, uint8_t g, uint8_t b, int w = 48, int h = 32) {
  Image8 image = Image8::create(w, h, 3);
  for (size_t i = 0; i < image.pixels.size(); i += 3) {
    image.pixels[i] = r;
    image.pixels[i + 1] = g;
    image.pixels[i + 2] = b;
  }
  return image;
}

// The paper's color pipeline for two flat colors, written out here in doubles: no edges, and
// filtering a flat image changes nothing, so FLIP is the remapped HyAB distance.
double flatFlip(glm::dvec3 a, glm::dvec3 b) {
  auto lab = [](glm::dvec3 srgb) {
    glm::dvec3 lin(srgbToLinear(float(srgb.x)), srgbToLinear(float(srgb.y)),
                   srgbToLinear(float(srgb.z)));
    double X = 0.41238656 * lin.x + 0.35759149 * lin.y + 0.18045049 * lin.z;
    double Y = 0.21263682 * lin.x + 0.71518298 * lin.y + 0.07218030 * lin.z;
    double Z = 0.01933062 * lin.x + 0.11919716 * lin.y + 0.95037259 * lin.z;
    double wx = 0.95045593, wz = 1.08905775;  // the white of these primaries
    auto f = [](double t) {
      return t > std::pow(6.0 / 29, 3) ? std::cbrt(t) : t / (3 * std::pow(6.0 / 29, 2)) + 4.0 / 29;
    };
    double L = 116 * f(Y) - 16, A = 500 * (f(X / wx) - f(Y)), B = 200 * (f(Y) - f(Z / wz));
    return glm::dvec3(L, 0.01 * L * A, 0.01 * L * B);  // Hunt-adjusted
  };
  auto hyab = [](glm::dvec3 p, glm::dvec3 q) {
    return std::abs(p.x - q.x) + std::hypot(p.y - q.y, p.z - q.z);
  };
  double cmax = std::pow(hyab(lab({0, 1, 0}), lab({0, 0, 1})), 0.7);
  double e = std::pow(hyab(lab(a), lab(b)), 0.7);
  return e < 0.4 * cmax ? 0.95 / (0.4 * cmax) * e : 0.95 + (e - 0.4 * cmax) / (0.6 * cmax) * 0.05;
}

TEST(Flip, IdenticalImagesHaveNoError) {
  Image8 a = flat(200, 100, 50);
  for (int i = 0; i < 48; ++i) a.at(i, 10)[0] = 0;  // an edge, too
  auto r = computeFlip(a, a);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->mean, 0.0f);
  EXPECT_EQ(r->max, 0.0f);
}

TEST(Flip, FlatColorShiftsGiveTheRemappedHyabDistance) {
  for (auto [shift, channel] : {std::pair{8, 0}, std::pair{32, 1}, std::pair{64, 2}}) {
    glm::ivec3 a(128, 128, 128), b = a;
    b[channel] += shift;
    auto r = computeFlip(flat(uint8_t(a.x), uint8_t(a.y), uint8_t(a.z)),
                         flat(uint8_t(b.x), uint8_t(b.y), uint8_t(b.z)));
    ASSERT_TRUE(r);
    double want = flatFlip(glm::dvec3(a) / 255.0, glm::dvec3(b) / 255.0);
    EXPECT_NEAR(r->mean, want, 2e-3) << "channel " << channel << " + " << shift;
    EXPECT_NEAR(r->max, want, 2e-3);
  }
  // Black against white: near the top of the scale (0.967 by the same formulas).
  auto bw = computeFlip(flat(0, 0, 0), flat(255, 255, 255));
  ASSERT_TRUE(bw);
  EXPECT_NEAR(bw->mean, flatFlip({0, 0, 0}, {1, 1, 1}), 2e-3);
  EXPECT_GT(bw->mean, 0.95f);
}

TEST(Flip, AMovedEdgeIsSeenAlongTheEdgeOnly) {
  Image8 a = flat(30, 30, 30, 64, 64), b = a;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (x >= 32) std::fill_n(a.at(x, y), 3, uint8_t(220));
      if (x >= 33) std::fill_n(b.at(x, y), 3, uint8_t(220));
    }
  auto r = computeFlip(a, b);
  ASSERT_TRUE(r);
  EXPECT_GT(*r->errors.at(32, 32), 0.3f);
  EXPECT_LT(*r->errors.at(5, 32), 0.01f);
  EXPECT_LT(*r->errors.at(60, 32), 0.01f);
}

TEST(Metrics, PsnrAndSsim) {
  Image8 a = flat(100, 150, 200), b = a;
  for (uint8_t& v : b.pixels) ++v;
  EXPECT_TRUE(std::isinf(*computePsnr(a, a)));
  EXPECT_NEAR(*computePsnr(a, b), 20.0 * std::log10(255.0), 1e-6);
  EXPECT_NEAR(*computeSsim(a, a), 1.0, 1e-12);
  Image8 noisy = a;
  for (size_t i = 0; i < noisy.pixels.size(); i += 7)
    noisy.pixels[i] = uint8_t(noisy.pixels[i] ^ 0x40);
  double s = *computeSsim(a, noisy);
  EXPECT_LT(s, 0.99);
  EXPECT_GT(s, 0.0);
  EXPECT_FALSE(computePsnr(a, flat(1, 2, 3, 10, 10)));
  EXPECT_FALSE(computeFlip(a, flat(1, 2, 3, 10, 10)));
}

TEST(Flip, HeatMapRunsFromBlackToLightYellow) {
  ImageF e = ImageF::create(2, 1, 1);
  e.pixels = {0.0f, 1.0f};
  Image8 heat = flipHeatMap(e);
  EXPECT_LT(heat.at(0, 0)[0] + heat.at(0, 0)[1] + heat.at(0, 0)[2], 10);
  EXPECT_GT(heat.at(1, 0)[0], 240);
  EXPECT_GT(heat.at(1, 0)[1], 200);
}

// Catches the threaded convolution's middle (no mirrored taps) off by one against its borders:
// FLIP is symmetric, so a pair mirrored left to right has its errors mirrored, up to the order
// of a sum; and an image narrower than the kernels, all border, works.
TEST(Flip, MirroredImagesHaveMirroredErrors) {
  for (auto [w, h] : {std::pair{97, 41}, std::pair{7, 5}}) {
    Pcg32 rng(7);
    Image8 a = Image8::create(w, h, 3), b = Image8::create(w, h, 3);
    for (size_t i = 0; i < a.pixels.size(); ++i) {
      a.pixels[i] = uint8_t(rng.nextU32() & 255u);
      b.pixels[i] = uint8_t(std::min(255u, a.pixels[i] + (rng.nextU32() & 63u)));
    }
    auto mirrored = [&](const Image8& image) {
      Image8 m = image;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          for (int c = 0; c < 3; ++c)
            m.pixels[size_t((y * w + x) * 3 + c)] =
                image.pixels[size_t((y * w + w - 1 - x) * 3 + c)];
      return m;
    };
    auto f = computeFlip(a, b), g = computeFlip(mirrored(a), mirrored(b));
    ASSERT_TRUE(f && g);
    float worst = 0.0f;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        worst = std::max(worst, std::abs(f->errors.pixels[size_t(y * w + x)] -
                                         g->errors.pixels[size_t(y * w + w - 1 - x)]));
    EXPECT_LT(worst, 1e-4f) << w << "x" << h;
    EXPECT_GT(f->mean, 0.01f);
  }
}

// Catches an index skipped or run twice, on any thread count.
// The probe's FLIP at one pixel: over the window of flipSupport around it, the same value as
// over the whole picture, at the corners, the edges and inside, on noise (every filter tap
// counts). Catches a window narrower than the filters, and a window cut at the wrong place.
TEST(Flip, FlipAtAPixelIsTheWholePicturesValueThere) {
  Pcg32 rng(7);
  Image8 a = Image8::create(61, 47, 3), b = Image8::create(61, 47, 3);
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    a.pixels[i] = uint8_t(rng.nextFloat() * 255.0f);
    b.pixels[i] = uint8_t(rng.nextFloat() * 255.0f);
  }
  auto whole = computeFlip(a, b);
  ASSERT_TRUE(whole);
  EXPECT_EQ(flipSupport(), 10);  // at 67 pixels per degree
  for (auto [x, y] : {std::pair{0, 0}, {60, 46}, {30, 23}, {5, 40}, {11, 11}, {49, 35}, {60, 0}}) {
    auto at = flipAt(a, b, x, y);
    ASSERT_TRUE(at);
    EXPECT_EQ(*at, whole->errors.pixels[size_t(y) * 61 + size_t(x)]) << x << "," << y;
  }
  EXPECT_FALSE(flipAt(a, b, 61, 0));
}

TEST(Parallel, EveryIndexOnce) {
  for (int threads : {1, 2, 3, 8})
    for (size_t count : {size_t(0), size_t(1), size_t(5), size_t(1000)}) {
      std::vector<std::atomic<int>> seen(count);
      parallelFor(
          count, [&](size_t i) { seen[i]++; }, threads);
      for (size_t i = 0; i < count; ++i) EXPECT_EQ(seen[i].load(), 1) << i << " of " << count;
    }
}

}  // namespace
}  // namespace shadelab
