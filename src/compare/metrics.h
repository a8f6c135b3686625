// Image comparison: FLIP (Andersson et al. 2020, "FLIP: A Difference Evaluator for Alternating
// Images", LDR version, implemented from the paper), PSNR and SSIM, and a heat map.
#pragma once

#include "base/error.h"
#include "base/image.h"

namespace shadelab {

struct FlipResult {
  ImageF errors;  // per pixel, 0 (no perceived difference) .. 1
  float mean = 0.0f;
  float max = 0.0f;
};

// Observer: 0.7 m from a 0.7 m wide 3840-pixel monitor, the paper's default (67 pixels/degree).
inline constexpr float kFlipPixelsPerDegree = 67.0206f;

// Both images sRGB 8-bit, same size, RGB (other channel counts are converted).
Result<FlipResult> computeFlip(const Image8& reference, const Image8& test,
                               float pixelsPerDegree = kFlipPixelsPerDegree);
// The radius, in pixels, of the widest filter FLIP applies (its CSF and feature kernels): a
// pixel's error depends on the pixels within it alone.
int flipSupport(float pixelsPerDegree = kFlipPixelsPerDegree);
// The pixels within flipSupport of (x, y) in a width x height picture: what FLIP there reads.
struct FlipWindow {
  int x = 0, y = 0, width = 0, height = 0;
};
FlipWindow flipWindow(int x, int y, int width, int height,
                      float pixelsPerDegree = kFlipPixelsPerDegree);
// FLIP at pixel (x, y) alone (the probe's): computeFlip over its flipWindow, which gives that
// pixel the value computeFlip over the whole picture gives it.
Result<float> flipAt(const Image8& reference, const Image8& test, int x, int y,
                     float pixelsPerDegree = kFlipPixelsPerDegree);
// 10 log10(1 / MSE) over the RGB values in [0, 1]; infinity for identical images.
Result<double> computePsnr(const Image8& a, const Image8& b);
// Wang et al. 2004 on luma (Rec. 601 of the sRGB values): 11x11 Gaussian window, sigma 1.5,
// K1 0.01, K2 0.03; the mean SSIM, 1 for identical images.
Result<double> computeSsim(const Image8& a, const Image8& b);

// FLIP errors as colors: the magma map (black 0 .. light yellow 1), RGB8.
Image8 flipHeatMap(const ImageF& errors);

}  // namespace shadelab
