// What `probe` reports for one pixel (the CLI's, the viewer's and the page's): the tracer's terms
// there (trace/probe.h), both renderers' values, FLIP at the pixel and a watched expression's
// value; assembled once, from the pictures each caller has.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "base/error.h"
#include "base/image.h"
#include "explain/watch.h"
#include "trace/probe.h"

namespace shadelab {

// A renderer's value at a pixel: linear, and the sRGB bytes of its picture.
struct PixelValue {
  glm::vec3 linear{0.0f};
  glm::ivec3 srgb{0};
};
// Pixel (x, y) of `image`; linear from `linear` where given, else the bytes decoded.
PixelValue pixelValue(const Image8& image, const ImageF* linear, int x, int y);

// What `probe` reports (the CLI's and the page's): the terms, both renderers' values, FLIP
// there, and a watched expression's value.
struct ProbeReport {
  PixelProbe terms;
  glm::ivec2 pixel{0}, size{0};
  PixelValue raster;
  std::optional<PixelValue> tracer;  // none where the scene cannot be traced (tracerError says)
  std::string tracerError;
  float flip = 0.0f;  // FLIP at the pixel, of the raster against the tracer
  struct Watched {
    ShaderWatch watch;
    int components = 0;  // 0: the line did not run for this pixel
    glm::vec3 value{0.0f};
  };
  std::optional<Watched> watched;
  std::string watchError;  // a watch on whose map could not be drawn: why
};
// As `probe --json` writes it (docs/explain.md): position, normal, lights, raster, tracer, flip...
std::string probeReportJson(const ProbeReport& report);
// As `probe` prints it.
std::vector<std::string> describeProbeReport(const ProbeReport& report);

// The pictures a probe reads at its pixel, as the caller has them.
struct ProbeInputs {
  glm::ivec2 pixel{0}, size{0};
  const Image8* raster = nullptr;  // the rasterizer's picture at `size`
  // The tracer's picture at `size` (whole, or traced over the pixel's FLIP window alone:
  // compare/metrics.h flipWindow), its linear values where they are the picture's; none: why.
  const Image8* traced = nullptr;
  const ImageF* tracedLinear = nullptr;
  std::string tracerError;
  // A watch's map at `size` (explain/watch.h), where one is on.
  const WatchMap* watched = nullptr;
  const ShaderWatch* watch = nullptr;
};
// The report: the values at the pixel, FLIP there (the whole picture's value: flipAt).
Result<ProbeReport> assembleProbe(PixelProbe terms, const ProbeInputs& in);

// As `probe --json` writes it (docs/explain.md): position, normal, lights, raster, tracer, flip...
std::string probeReportJson(const ProbeReport& report);
// As `probe` prints it.
std::vector<std::string> describeProbeReport(const ProbeReport& report);

}  // namespace shadelab
