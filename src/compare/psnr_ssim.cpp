// PSNR and SSIM.
#include <cmath>
#include <limits>
#include <vector>

#include "base/parallel.h"
#include "compare/metrics.h"

namespace shadelab {

namespace {

Result<void> sameSize(const Image8& a, const Image8& b) {
  if (a.width != b.width || a.height != b.height)
    return makeError("images differ in size: {}x{} and {}x{}", a.width, a.height, b.width,
                     b.height);
  return {};
}

}  // namespace

Result<double> computePsnr(const Image8& a, const Image8& b) {
  if (auto r = sameSize(a, b); !r) return r.error();
  Image8 x = convertChannels(a, 3), y = convertChannels(b, 3);
  double se = 0.0;
  for (size_t i = 0; i < x.pixels.size(); ++i) {
    double d = (double(x.pixels[i]) - double(y.pixels[i])) / 255.0;
    se += d * d;
  }
  double mse = se / double(x.pixels.size());
  return mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(1.0 / mse);
}

Result<double> computeSsim(const Image8& a, const Image8& b) {
  if (auto r = sameSize(a, b); !r) return r.error();
  const int w = a.width, h = a.height, radius = 5;
  auto luma = [](const Image8& image) {
    Image8 rgb = convertChannels(image, 3);
    std::vector<double> y(size_t(image.width) * size_t(image.height));
    for (size_t i = 0; i < y.size(); ++i) {
      const uint8_t* p = &rgb.pixels[i * 3];
      y[i] = (0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]) / 255.0;
    }
    return y;
  };
  std::vector<double> x = luma(a), y = luma(b);
  double g[2 * radius + 1], gs = 0.0;
  for (int i = -radius; i <= radius; ++i)
    gs += g[i + radius] = std::exp(-i * i / (2.0 * 1.5 * 1.5));
  for (double& v : g) v /= gs;
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  // Row by row over every core; the total in row order, whatever the thread count.
  std::vector<double> rows(size_t(h), 0.0);
  parallelFor(size_t(h), [&](size_t row) {
    const int py = int(row);
    for (int px = 0; px < w; ++px) {
      double mx = 0, my = 0, sxx = 0, syy = 0, sxy = 0, wsum = 0;
      for (int j = -radius; j <= radius; ++j)
        for (int i = -radius; i <= radius; ++i) {
          int qx = px + i, qy = py + j;
          if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
          double wt = g[i + radius] * g[j + radius];
          double u = x[size_t(qy * w + qx)], v = y[size_t(qy * w + qx)];
          mx += wt * u;
          my += wt * v;
          sxx += wt * u * u;
          syy += wt * v * v;
          sxy += wt * u * v;
          wsum += wt;
        }
      mx /= wsum;
      my /= wsum;
      double vx = sxx / wsum - mx * mx, vy = syy / wsum - my * my, cxy = sxy / wsum - mx * my;
      rows[row] +=
          ((2 * mx * my + c1) * (2 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2));
    }
  });
  double total = 0.0;
  for (double r : rows) total += r;
  return total / (double(w) * double(h));
}

}  // namespace shadelab
