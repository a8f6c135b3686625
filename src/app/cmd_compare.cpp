// `shadelab compare A B`: FLIP (mean, max), PSNR and SSIM of two images, and a FLIP heat map.
#include <cmath>

#include <fmt/format.h>

#include "app/app.h"
#include "base/image_io.h"
#include "compare/metrics.h"

namespace shadelab {

Result<ImageComparison> compareImages(const Image8& reference, const Image8& test) {
  auto flip = computeFlip(reference, test);
  if (!flip) return flip.error();
  auto psnr = computePsnr(reference, test);
  auto ssim = computeSsim(reference, test);
  return ImageComparison{.flipMean = flip->mean,
                         .flipMax = flip->max,
                         .psnr = *psnr,
                         .ssim = *ssim,
                         .heat = flipHeatMap(flip->errors)};
}

std::string formatComparison(const ImageComparison& c) {
  return fmt::format("FLIP mean {:.4f} max {:.4f} | PSNR {} | SSIM {:.4f}", c.flipMean, c.flipMax,
                     std::isinf(c.psnr) ? std::string("inf") : fmt::format("{:.2f} dB", c.psnr),
                     c.ssim);
}

int runCompareFiles(const std::string& a, const std::string& b, const std::string& heat) {
  auto fail = [](const std::string& m) {
    fmt::print(stderr, "shadelab: {}\n", m);
    return kExitUsage;
  };
  if (!heat.empty())
    if (auto r = checkOutputFile(heat); !r) return fail(r.error().message);
  auto ia = loadImage8(a, 3);
  if (!ia) return fail(ia.error().message);
  auto ib = loadImage8(b, 3);
  if (!ib) return fail(ib.error().message);
  auto c = compareImages(*ia, *ib);
  if (!c) return fail(fmt::format("compare {} {}: {}", a, b, c.error().message));
  fmt::print("{}\n", formatComparison(*c));
  if (!heat.empty()) {
    if (auto r = saveImage(c->heat, heat); !r) return fail(r.error().message);
    fmt::print("{}\n", heat);
  }
  return 0;
}

}  // namespace shadelab
