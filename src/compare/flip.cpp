// LDR-FLIP, from the paper: colors filtered by the eye's contrast sensitivity in an opponent
// space, compared in a Hunt-adjusted CIELab with the HyAB distance and remapped; edges and
// points compared separately; the two combined as color^(1 - feature).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "base/color.h"
#include "base/parallel.h"
#include "compare/metrics.h"

namespace shadelab {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// sRGB primaries, D65 (column-major for glm: these are the matrices' columns).
const glm::mat3 kRgbToXyz(0.41238656f, 0.21263682f, 0.01933062f,  //
                          0.35759149f, 0.71518298f, 0.11919716f,  //
                          0.18045049f, 0.07218030f, 0.95037259f);
const glm::mat3 kXyzToRgb = glm::inverse(kRgbToXyz);
const glm::vec3 kWhite = kRgbToXyz * glm::vec3(1.0f);  // the reference illuminant

// YyCxCz: CIELab with the cube roots left out (linear in XYZ), so it can be filtered.
glm::vec3 linearToYcxcz(glm::vec3 rgb) {
  glm::vec3 xyz = kRgbToXyz * rgb / kWhite;
  return {116.0f * xyz.y - 16.0f, 500.0f * (xyz.x - xyz.y), 200.0f * (xyz.y - xyz.z)};
}
glm::vec3 ycxczToLinear(glm::vec3 c) {
  float y = (c.x + 16.0f) / 116.0f;
  glm::vec3 xyz(y + c.y / 500.0f, y, y - c.z / 200.0f);
  return kXyzToRgb * (xyz * kWhite);
}
glm::vec3 linearToLab(glm::vec3 rgb) {
  glm::vec3 xyz = kRgbToXyz * rgb / kWhite;
  auto f = [](float t) {
    const float d = 6.0f / 29.0f;
    return t > d * d * d ? std::cbrt(t) : t / (3.0f * d * d) + 4.0f / 29.0f;
  };
  glm::vec3 g(f(xyz.x), f(xyz.y), f(xyz.z));
  return {116.0f * g.y - 16.0f, 500.0f * (g.x - g.y), 200.0f * (g.y - g.z)};
}
// Hunt: chroma matters less in the dark.
glm::vec3 hunt(glm::vec3 lab) {
  return {lab.x, 0.01f * lab.x * lab.y, 0.01f * lab.x * lab.z};
}
float hyab(glm::vec3 a, glm::vec3 b) {
  glm::vec3 d = a - b;
  return std::abs(d.x) + std::sqrt(d.y * d.y + d.z * d.z);
}

// A separable kernel: sum over terms of weight * x(i) * y(j).
struct Kernel {
  int radius = 0;
  std::vector<std::vector<float>> x, y;
  std::vector<float> weight;
};

int mirror(int i, int n) {
  if (n == 1) return 0;
  while (i < 0 || i >= n) i = i < 0 ? -i - 1 : 2 * n - 1 - i;
  return i;
}

// One row of a horizontal pass: the taps summed in the same order at every pixel, the borders
// mirrored, the middle (where no tap leaves the row) without a test per tap.
void convolveRow(const float* in, float* out, int w, const std::vector<float>& taps, int radius) {
  auto at = [&](int x) {
    float s = 0.0f;
    for (int i = -radius; i <= radius; ++i) s += taps[size_t(i + radius)] * in[mirror(x + i, w)];
    return s;
  };
  int lo = std::min(radius, w), hi = std::max(lo, w - radius);
  for (int x = 0; x < lo; ++x) out[x] = at(x);
  for (int x = lo; x < hi; ++x) {
    float s = 0.0f;
    const float* p = in + x - radius;
    for (int i = 0; i <= 2 * radius; ++i) s += taps[size_t(i)] * p[i];
    out[x] = s;
  }
  for (int x = hi; x < w; ++x) out[x] = at(x);
}

// One channel, convolved with mirrored borders, rows and then columns over every core. `tmp`
// is scratch, kept between calls (fresh pages cost the kernel's zeroing).
std::vector<float> convolve(const std::vector<float>& in, int w, int h, const Kernel& k,
                            std::vector<float>& tmp) {
  std::vector<float> out(in.size(), 0.0f);
  tmp.resize(in.size());
  const size_t width = size_t(w);
  for (size_t t = 0; t < k.weight.size(); ++t) {
    parallelFor(size_t(h), [&](size_t y) {
      convolveRow(&in[y * width], &tmp[y * width], w, k.x[t], k.radius);
    });
    parallelFor(size_t(h), [&](size_t row) {
      int y = int(row);
      float* o = &out[row * width];
      std::vector<float> s(width, 0.0f);  // the column sums of this row, tap by tap
      for (int j = -k.radius; j <= k.radius; ++j) {
        const float c = k.y[t][size_t(j + k.radius)];
        const float* src = &tmp[size_t(mirror(y + j, h)) * width];
        for (size_t x = 0; x < width; ++x) s[x] += c * src[x];
      }
      for (size_t x = 0; x < width; ++x) o[x] += k.weight[t] * s[x];
    });
  }
  return out;
}

// The contrast sensitivity of a channel as a sum of Gaussians (paper, table 1), normalized.
Kernel csfKernel(float ppd, float a1, float b1, float a2, float b2) {
  const float maxB = 0.04f;  // the widest of all channels sets one radius for all
  Kernel k;
  k.radius = int(std::ceil(3.0f * std::sqrt(maxB / (2.0f * kPi * kPi)) * ppd));
  float total = 0.0f;
  for (auto [a, b] : {std::pair{a1, b1}, std::pair{a2, b2}}) {
    if (a == 0.0f) continue;
    std::vector<float> g(size_t(2 * k.radius + 1));
    float sum = 0.0f;
    for (int i = -k.radius; i <= k.radius; ++i) {
      float d = float(i) / ppd;  // degrees
      g[size_t(i + k.radius)] = std::exp(-kPi * kPi * d * d / b);
      sum += g[size_t(i + k.radius)];
    }
    // a sqrt(pi / b) exp(-pi^2 r^2 / b) = (that factor) * g(x) g(y)
    k.x.push_back(g);
    k.y.push_back(g);
    float w = a * std::sqrt(kPi / b);
    k.weight.push_back(w);
    total += w * sum * sum;
  }
  for (float& w : k.weight) w /= total;
  return k;
}

// Edge (first derivative) or point (second derivative) detector, each sign normalized to 1.
Kernel featureKernel(float ppd, bool edge) {
  float sd = 0.5f * 0.082f * ppd;
  Kernel k;
  k.radius = int(std::ceil(3.0f * sd));
  std::vector<float> f(size_t(2 * k.radius + 1)), g(f.size());
  float gSum = 0.0f, pos = 0.0f, neg = 0.0f;
  for (int i = -k.radius; i <= k.radius; ++i) {
    float x = float(i);
    float e = std::exp(-x * x / (2.0f * sd * sd));
    g[size_t(i + k.radius)] = e;
    gSum += e;
    float v = edge ? -x * e : (x * x / (sd * sd) - 1.0f) * e;
    f[size_t(i + k.radius)] = v;
    (v > 0.0f ? pos : neg) += v;
  }
  for (float& v : f) v = v > 0.0f ? v / (pos * gSum) : v < 0.0f ? v / (-neg * gSum) : 0.0f;
  k.x = {f};
  k.y = {g};
  k.weight = {1.0f};
  return k;
}

Kernel transposed(Kernel k) {
  std::swap(k.x, k.y);
  return k;
}

// An sRGB image in the opponent space YCxCz (per channel), and its achromatic channel in [0, 1].
void toOpponent(const Image8& image, std::vector<float> (&opponent)[3], std::vector<float>& luma) {
  Image8 rgb = convertChannels(image, 3);
  const size_t n = size_t(rgb.width) * size_t(rgb.height);
  for (auto& c : opponent) c.resize(n);
  luma.resize(n);
  const size_t w = size_t(rgb.width);
  parallelFor(size_t(rgb.height), [&](size_t y) {
    for (size_t i = y * w; i < (y + 1) * w; ++i) {
      const uint8_t* p = &rgb.pixels[i * 3];
      glm::vec3 c = linearToYcxcz({srgb8ToLinear(p[0]), srgb8ToLinear(p[1]), srgb8ToLinear(p[2])});
      for (int k = 0; k < 3; ++k) opponent[k][i] = c[k];
      luma[i] = (c.x + 16.0f) / 116.0f;  // achromatic, in [0, 1]
    }
  });
}

// Features: edges and points of the achromatic channel (x and y responses of each).
void featureMaps(const std::vector<float>& luma, int w, int h, float ppd,
                 std::vector<float> (&features)[4], std::vector<float>& tmp) {
  const Kernel edge = featureKernel(ppd, true), point = featureKernel(ppd, false);
  features[0] = convolve(luma, w, h, edge, tmp);
  features[1] = convolve(luma, w, h, transposed(edge), tmp);
  features[2] = convolve(luma, w, h, point, tmp);
  features[3] = convolve(luma, w, h, transposed(point), tmp);
}

}  // namespace

Result<FlipResult> computeFlip(const Image8& reference, const Image8& test, float ppd) {
  if (reference.width != test.width || reference.height != test.height)
    return makeError("images differ in size: {}x{} and {}x{}", reference.width, reference.height,
                     test.width, test.height);
  const int w = reference.width, h = reference.height;
  const size_t n = size_t(w) * size_t(h);
  std::vector<float> opponent[2][3], luma[2];
  toOpponent(reference, opponent[0], luma[0]);
  toOpponent(test, opponent[1], luma[1]);
  // Color: CSF-filtered, back to linear RGB (clamped), Hunt-adjusted Lab, HyAB, remapped.
  const Kernel csf[3] = {csfKernel(ppd, 1.0f, 0.0047f, 0.0f, 1e-5f),
                         csfKernel(ppd, 1.0f, 0.0053f, 0.0f, 1e-5f),
                         csfKernel(ppd, 34.1f, 0.04f, 13.5f, 0.025f)};
  std::vector<float> filtered[2][3], tmp;
  for (int m = 0; m < 2; ++m)
    for (int k = 0; k < 3; ++k) filtered[m][k] = convolve(opponent[m][k], w, h, csf[k], tmp);
  const float qc = 0.7f, pc = 0.4f, pt = 0.95f, qf = 0.5f;
  const float cmax = std::pow(hyab(hunt(linearToLab({0, 1, 0})), hunt(linearToLab({0, 0, 1}))), qc);
  std::vector<float> features[2][4];
  for (int m = 0; m < 2; ++m) featureMaps(luma[m], w, h, ppd, features[m], tmp);
  FlipResult result{.errors = ImageF::create(w, h, 1)};
  // Row by row over every core; the sum in row order, whatever the thread count.
  std::vector<double> rowSums(size_t(h), 0.0);
  std::vector<float> rowMax(size_t(h), 0.0f);
  parallelFor(size_t(h), [&](size_t y) {
    for (size_t i = y * size_t(w); i < (y + 1) * size_t(w); ++i) {
      glm::vec3 lab[2];
      for (int m = 0; m < 2; ++m) {
        glm::vec3 rgb = ycxczToLinear({filtered[m][0][i], filtered[m][1][i], filtered[m][2][i]});
        lab[m] = hunt(linearToLab(glm::clamp(rgb, 0.0f, 1.0f)));
      }
      float e = std::pow(hyab(lab[0], lab[1]), qc);
      float color = e < pc * cmax ? pt / (pc * cmax) * e
                                  : pt + (e - pc * cmax) / (cmax - pc * cmax) * (1.0f - pt);
      auto magnitude = [&](int m, int k) {
        return std::hypot(features[m][k][i], features[m][k + 1][i]);
      };
      float edgeDiff = std::abs(magnitude(0, 0) - magnitude(1, 0));
      float pointDiff = std::abs(magnitude(0, 2) - magnitude(1, 2));
      float feature = std::pow(std::max(edgeDiff, pointDiff) / std::sqrt(2.0f), qf);
      float flip = std::pow(color, 1.0f - feature);
      result.errors.pixels[i] = flip;
      rowSums[y] += flip;
      rowMax[y] = std::max(rowMax[y], flip);
    }
  });
  double sum = 0.0;
  for (size_t y = 0; y < size_t(h); ++y) {
    sum += rowSums[y];
    result.max = std::max(result.max, rowMax[y]);
  }
  result.mean = float(sum / double(n));
  return result;
}

int flipSupport(float ppd) {
  return std::max(csfKernel(ppd, 1.0f, 0.0047f, 0.0f, 1e-5f).radius,
                  featureKernel(ppd, true).radius);
}

FlipWindow flipWindow(int x, int y, int width, int height, float ppd) {
  const int r = flipSupport(ppd);
  FlipWindow w{.x = std::max(0, x - r), .y = std::max(0, y - r)};
  w.width = std::min(width, x + r + 1) - w.x;
  w.height = std::min(height, y + r + 1) - w.y;
  return w;
}

Result<float> flipAt(const Image8& reference, const Image8& test, int x, int y, float ppd) {
  if (reference.width != test.width || reference.height != test.height)
    return makeError("images differ in size: {}x{} and {}x{}", reference.width, reference.height,
                     test.width, test.height);
  if (x < 0 || y < 0 || x >= reference.width || y >= reference.height)
    return makeError("pixel {},{} outside the {}x{} picture", x, y, reference.width,
                     reference.height);
  // The window's edges lie beyond the pixel's filters, or are the picture's own (mirrored alike).
  const FlipWindow win = flipWindow(x, y, reference.width, reference.height, ppd);
  auto crop = [&](const Image8& im) {
    Image8 out = Image8::create(win.width, win.height, im.channels);
    for (int row = 0; row < win.height; ++row)
      std::copy_n(im.at(win.x, win.y + row), size_t(win.width) * size_t(im.channels),
                  out.at(0, row));
    return out;
  };
  auto f = computeFlip(crop(reference), crop(test), ppd);
  if (!f) return f.error();
  return f->errors.pixels[size_t(y - win.y) * size_t(win.width) + size_t(x - win.x)];
}

Image8 flipHeatMap(const ImageF& errors) {
  // Matt Zucker's polynomial fit of matplotlib's magma.
  const glm::vec3 c[7] = {{-0.002136485f, -0.000749655f, -0.005386128f},
                          {0.251660541f, 0.677523244f, 2.494026599f},
                          {8.353717279f, -3.577719515f, 0.314467903f},
                          {-27.668733086f, 14.264730781f, -13.649213188f},
                          {52.176139812f, -27.943606072f, 12.944169442f},
                          {-50.768525365f, 29.046582821f, 4.234152994f},
                          {18.655705066f, -11.489773520f, -5.601961509f}};
  Image8 heat = Image8::create(errors.width, errors.height, 3);
  for (size_t i = 0; i < errors.pixels.size(); ++i) {
    float t = std::clamp(errors.pixels[i], 0.0f, 1.0f);
    glm::vec3 v = c[6];
    for (int k = 5; k >= 0; --k) v = c[k] + t * v;
    for (int k = 0; k < 3; ++k)
      heat.pixels[i * 3 + size_t(k)] = uint8_t(std::lround(std::clamp(v[k], 0.0f, 1.0f) * 255.0f));
  }
  return heat;
}

}  // namespace shadelab
