// `shadelab compare A B`: FLIP (mean, max), PSNR and SSIM of two images (or of two scene files
// rendered alike), and a FLIP heat map; text or JSON, and an exit code for graders.
#include <cmath>

#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.h"
#include "base/image_io.h"
#include "compare/metrics.h"
#include "scenefile/scene_file.h"

namespace shadelab {

namespace fs = std::filesystem;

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

int reportComparison(const ImageComparison& c, const std::string& reference,
                     const std::string& test, const std::string& heat, const CompareOptions& o) {
  bool failed = o.failAbove >= 0.0f && !(c.flipMean <= double(o.failAbove));
  if (o.json) {
    auto number = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
    nlohmann::json j = {{"reference", reference},    {"test", test},
                        {"flip_mean", c.flipMean},   {"flip_max", c.flipMax},
                        {"psnr_db", number(c.psnr)}, {"ssim", c.ssim},
                        {"heat_map", heat},          {"failed", failed}};
    j["fail_above"] = o.failAbove >= 0.0f ? nlohmann::json(o.failAbove) : nlohmann::json();
    fmt::print("{}\n", j.dump());
  } else {
    fmt::print("{}\n", formatComparison(c));
    if (!heat.empty()) fmt::print("{}\n", heat);
    if (failed)
      fmt::print(stderr, "shadelab: FLIP mean {:.4f} is above --fail-above {}\n", c.flipMean,
                 o.failAbove);
  }
  return failed ? 1 : 0;
}

namespace {

Result<std::pair<Image8, Image8>> renderSceneFiles(const std::string& a, const std::string& b,
                                                   const TracedSceneOptions& o) {
  if (auto r = checkRenderSettings(o.size, o.time, 4); !r) return r.error();
  auto size = parseSize(o.size);
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  std::vector<Image8> images;
  for (const std::string& file : {a, b}) {
    auto spec = openScene(file);
    if (!spec) return spec.error();
    auto built = buildSceneWithSets(**spec, o.sets, o.time, /*onlyKnown=*/true);
    if (!built) return built.error();
    auto image = rasterize(built->scene, *size, *shaderDir);
    if (!image) return makeError("{}: {}", file, image.error().message);
    images.push_back(std::move(*image));
  }
  return std::pair{std::move(images[0]), std::move(images[1])};
}

}  // namespace

int runCompareFiles(const std::string& a, const std::string& b, const CompareOptions& o) {
  auto fail = [](const std::string& m) {
    fmt::print(stderr, "shadelab: {}\n", m);
    return kExitUsage;
  };
  bool scenes = isSceneFile(a) && isSceneFile(b);
  std::string heat = o.output;
  if (heat.empty() && scenes)
    heat = fmt::format("{}-vs-{}.png", fs::path(a).stem().string(), fs::path(b).stem().string());
  if (!heat.empty())
    if (auto r = checkOutputFile(heat); !r) return fail(r.error().message);
  Image8 ia, ib;
  if (scenes) {
    auto images = renderSceneFiles(a, b, o.traced);
    if (!images) return fail(images.error().message);
    ia = std::move(images->first);
    ib = std::move(images->second);
  } else {
    auto la = loadImage8(a, 3);
    if (!la) return fail(la.error().message);
    auto lb = loadImage8(b, 3);
    if (!lb) return fail(lb.error().message);
    ia = std::move(*la);
    ib = std::move(*lb);
  }
  auto c = compareImages(ia, ib);
  if (!c) return fail(fmt::format("compare {} {}: {}", a, b, c.error().message));
  if (!heat.empty())
    if (auto r = saveImage(c->heat, heat); !r) return fail(r.error().message);
  return reportComparison(*c, a, b, heat, o);
}

int runCompare(CompareOptions options) {
  const std::vector<std::string>& inputs = options.inputs;
  if (inputs.size() == 2 && options.againstTrace) {
    fmt::print(stderr, "shadelab: compare --trace takes one scene (raster against trace)\n");
    return kExitUsage;
  }
  if (inputs.size() == 2) return runCompareFiles(inputs[0], inputs[1], options);
  options.traced.scene = inputs[0];
  return runCompareScene(options);
}

}  // namespace shadelab
