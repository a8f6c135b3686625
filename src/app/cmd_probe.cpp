// `shadelab probe SCENE --pixel X,Y`: what one pixel sees — the surface, each light's terms (the
// tracer's equations: trace/probe.h) — beside the rasterizer's and the tracer's values there
// (what `render` and `trace` write at that size) and FLIP at that pixel.
#include <cstdio>
#include <regex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.h"
#include "base/color.h"
#include "check/watch.h"
#include "compare/metrics.h"
#include "gpu/context.h"
#include "raster/renderer.h"
#include "trace/probe.h"

namespace shadelab {

namespace {

using Json = nlohmann::ordered_json;

Json vec(glm::vec3 v) {
  return Json::array({v.x, v.y, v.z});
}

// A renderer's value at the pixel: linear, and the sRGB bytes of its picture.
struct PixelValue {
  glm::vec3 linear{0.0f};
  glm::ivec3 srgb{0};
};

PixelValue valueAt(const Image8& image, const ImageF* linear, int x, int y) {
  const uint8_t* p = image.at(x, y);
  PixelValue v{.srgb = {p[0], p[1], p[2]}};
  if (linear) {
    const float* f =
        &linear->pixels[(size_t(y) * size_t(linear->width) + size_t(x)) * size_t(linear->channels)];
    v.linear = {f[0], f[1], f[2]};
  } else {
    v.linear = {srgb8ToLinear(p[0]), srgb8ToLinear(p[1]), srgb8ToLinear(p[2])};
  }
  return v;
}

Json valueJson(const PixelValue& v) {
  return {{"linear", vec(v.linear)}, {"srgb", Json::array({v.srgb.x, v.srgb.y, v.srgb.z})}};
}

Json probeJson(const PixelProbe& p, glm::ivec2 pixel, glm::ivec2 size, const PixelValue& raster,
               const PixelValue& traced, float flip) {
  Json j = {{"pixel", Json::array({pixel.x, pixel.y})},
            {"size", Json::array({size.x, size.y})},
            {"hit", p.hit}};
  if (p.hit) {
    j["node"] = p.node;
    j["material"] = p.material;
    j["technique"] = std::string(techniqueName(p.technique));
    j["position"] = vec(p.position);
    j["normal"] = vec(p.normal);
    j["geometric_normal"] = vec(p.geometric);
    j["view"] = vec(p.view);
    j["albedo"] = vec(p.albedo);
    j["ambient"] = vec(p.ambient);
    Json lights = Json::array();
    for (const LightTerms& t : p.lights)
      lights.push_back({{"light", t.light},
                        {"L", vec(t.L)},
                        {"distance", std::isinf(t.distance) ? Json(nullptr) : Json(t.distance)},
                        {"n_dot_l", t.nDotL},
                        {"attenuation", t.attenuation},
                        {"cone", t.cone},
                        {"visibility", t.visibility},
                        {"diffuse", vec(t.diffuse)},
                        {"specular", vec(t.specular)}});
    j["lights"] = lights;
    j["direct"] = vec(p.direct);
  }
  j["raster"] = valueJson(raster);
  j["tracer"] = valueJson(traced);
  j["difference"] = vec(traced.linear - raster.linear);
  j["flip"] = flip;
  return j;
}

void printProbe(const PixelProbe& p, glm::ivec2 pixel, const PixelValue& raster,
                const PixelValue& traced, float flip) {
  auto v3 = [](glm::vec3 v) { return fmt::format("({:.4f}, {:.4f}, {:.4f})", v.x, v.y, v.z); };
  std::vector<std::string> lines = describeProbe(p);
  fmt::print("pixel {},{}: {}\n", pixel.x, pixel.y, lines.front());
  for (size_t i = 1; i < lines.size(); ++i) fmt::print("{}\n", lines[i]);
  fmt::print("  raster {} sRGB ({}, {}, {})\n", v3(raster.linear), raster.srgb.x, raster.srgb.y,
             raster.srgb.z);
  fmt::print("  tracer {} sRGB ({}, {}, {})\n", v3(traced.linear), traced.srgb.x, traced.srgb.y,
             traced.srgb.z);
  fmt::print("  difference {}  FLIP {:.4f}\n", v3(traced.linear - raster.linear), flip);
}

Result<glm::ivec2> parsePixel(const std::string& text, glm::ivec2 size) {
  std::smatch m;
  static const std::regex re(R"(^(\d{1,5}),(\d{1,5})$)");
  if (!std::regex_match(text, m, re))
    return makeError("--pixel '{}': expected X,Y (pixels, 0,0 top left)", text);
  glm::ivec2 p(std::stoi(m[1]), std::stoi(m[2]));
  if (p.x >= size.x || p.y >= size.y)
    return makeError("--pixel {},{}: outside the {}x{} picture (0..{}, 0..{})", p.x, p.y, size.x,
                     size.y, size.x - 1, size.y - 1);
  return p;
}

Result<void> probe(const ProbeOptions& o) {
  if (auto r = checkRenderSettings(o.trace.size, o.trace.time, 1); !r) return r.error();
  auto size = parseSize(o.trace.size);
  if (!size) return size.error();
  auto pixel = parsePixel(o.pixel, *size);
  if (!pixel) return pixel.error();
  auto scene = sceneFor(o.trace);
  if (!scene) return scene.error();
  auto shaderDir = findShaderDir(o.trace.shaderDir);
  if (!shaderDir) return shaderDir.error();
  auto terms = probePixel(*scene, size->x, size->y, pixel->x, pixel->y);
  if (!terms) return terms.error();
  auto raster = rasterize(*scene, *size, *shaderDir);  // as `render` draws it
  if (!raster) return raster.error();
  auto traced = traceFor(o.trace, *scene, *size);
  if (!traced) return traced.error();
  bool passes = !scene->passes.empty();
  if (auto r = applyPasses(o.trace, *scene, *traced); !r) return r.error();
  auto flip = computeFlip(traced->image, *raster);
  if (!flip) return flip.error();
  std::optional<WatchMap> watched;
  std::optional<ShaderWatch> watch;
  if (!o.watch.empty()) {
    auto w = parseShaderWatch(o.watch);
    if (!w) return w.error();
    auto context = createHeadlessContext({});
    if (!context) return context.error();
    auto map = renderWatch(*scene, *size, *shaderDir, *w);
    if (!map) return map.error();
    watch = *w;
    watched = std::move(*map);
  }
  PixelValue r = valueAt(*raster, nullptr, pixel->x, pixel->y);
  PixelValue t = valueAt(traced->image, passes ? nullptr : &traced->linear, pixel->x, pixel->y);
  float f = flip->errors.pixels[size_t(pixel->y) * size_t(size->x) + size_t(pixel->x)];
  Json watchJson;
  std::string watchLine;
  if (watched) {
    size_t i = size_t(pixel->y) * size_t(size->x) + size_t(pixel->x);
    int c = watched->components[i];
    glm::vec3 v = watched->values[i];
    Json value = Json::array();
    for (int k = 0; k < std::min(c, 3); ++k)
      value.push_back(std::isfinite(v[k]) ? Json(v[k])
                                          : Json(std::isnan(v[k]) ? "NaN"
                                                 : v[k] > 0       ? "Inf"
                                                                  : "-Inf"));
    watchJson = {{"file", watch->file},
                 {"line", watch->line},
                 {"expression", watch->expression},
                 {"ran", c > 0},
                 {"value", value}};
    watchLine =
        c == 0 ? fmt::format("  watch {}: the line did not run for this pixel", watch->expression)
               : fmt::format("  watch {} = {}", watch->expression, value.dump());
  }
  if (o.trace.json) {
    Json j = probeJson(*terms, *pixel, *size, r, t, f);
    if (watched) j["watch"] = watchJson;
    fmt::print("{}\n", j.dump(2));
  } else {
    printProbe(*terms, *pixel, r, t, f);
    if (watched) fmt::print("{}\n", watchLine);
  }
  return {};
}

}  // namespace

int runProbe(const ProbeOptions& options) {
  return exitCode(probe(options));
}

}  // namespace shadelab
