// The title slide's tracer, unrolled. The original (229 bytes of JavaScript):
//
//   for (P = 6400; C = 0, L = 4, P--; print(~~(C > 3 ? 99 : C * 33)))   // each pixel
//     for (; S = 3, o = 0, L--; C += o ? 0 : 1 / l)                      // each light
//       while (S--)                                                      // each circle
//         a = P / 80 * .1, b = d = P % 80 * .1, c = a + ~S, d -= S > 1 ? 1 : 2 << S,
//         a -= 5 * L & 5, b -= 3 * L & 6, l = a * a + b * b, i = a * c + b * d,
//         i += (i * i - (c * c + d * d) * l + l) ** .5, o |= l > i & i > 0
//
// For pixel P at (a, b) = (P / 80 / 10, (P mod 80) / 10) — a is the row plus a fraction that
// grows along it, as the golfed division leaves it — and light L at (5L & 5, 3L & 6), the pixel
// is lit by L unless one of the circles of radius 1 around (3, 1), (2, 4) and (1, 2) cuts
// the segment between them; a lit light adds 1/d^2, and the sum is clamped at 3 and scaled to 99.
#include "trace/golf.h"

#include <cmath>

#include <fmt/format.h>

namespace shadelab {

namespace {

// The value the program prints for pixel p of a size x size image (p counts from 0; the
// slide's P = p). Each operation is the JavaScript one, in doubles, so the bytes match.
int golfPixel(int p, int size) {
  const double scale = 8.0 / size;  // the slide: 80 px across 8 units, 0.1 a pixel
  double c = 0.0;
  for (int light = 3; light >= 0; --light) {
    bool occluded = false;
    double l = 0.0;
    for (int s = 2; s >= 0; --s) {
      // The ray from the pixel toward the light, against circle s (center offsets below).
      double a = double(p) / double(size) * scale;
      double b = double(p % size) * scale;
      double cx = a + double(~s);                  // a - s - 1
      double dy = b - double(s > 1 ? 1 : 2 << s);  // b - 1, b - 4, b - 2
      a -= double((5 * light) & 5);                // the light's position
      b -= double((3 * light) & 6);
      l = a * a + b * b;  // squared distance to the light
      double i = a * cx + b * dy;
      i += std::pow(i * i - (cx * cx + dy * dy) * l + l, 0.5);  // NaN: the line misses
      occluded |= (l > i) && (i > 0.0);
    }
    if (!occluded) c += 1.0 / l;
  }
  double value = c > 3.0 ? 99.0 : c * 33.0;
  return int(value);  // ~~ truncates toward zero
}

}  // namespace

Image8 traceGolf(int size) {
  Image8 image = Image8::create(size, size, 1);
  for (int p = size * size - 1; p >= 0; --p)
    image.pixels[size_t(size * size - 1 - p)] = uint8_t(golfPixel(p, size));
  return image;
}

std::string golfPgm(int size) {
  std::string out = fmt::format("P2 {} {} 99\n", size, size);
  for (int p = size * size - 1; p >= 0; --p) out += fmt::format("{}\n", golfPixel(p, size));
  return out;
}

}  // namespace shadelab
