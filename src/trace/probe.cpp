// One pixel's terms (trace/probe.h), from the tracer's world and equations.
#include "trace/probe.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "base/color.h"
#include "base/pcg.h"
#include "trace/shading.h"
#include "trace/world.h"

namespace shadelab {

namespace {

// The camera ray through the centre of pixel (x, y), as the tracer casts its samples.
Ray pixelRay(const Scene& scene, int width, int height, int x, int y) {
  glm::mat4 inverse =
      glm::inverse(scene.camera.projection(float(width) / float(height)) * scene.camera.view());
  return cameraRay(inverse, {(float(x) + 0.5f) / float(width) * 2.0f - 1.0f,
                             1.0f - (float(y) + 0.5f) / float(height) * 2.0f});
}

// Light l's terms at the hit, as shaders/common/lights.glsl computes them.
LightTerms terms(const Shader& shader, const Hit& h, const PixelProbe& p, const Material& m,
                 const Light& l, Pcg32& rng) {
  LightIncidence in = lightIncidence(l, h.p);
  LightTerms t{.L = in.toLight, .distance = in.distance};
  t.nDotL = glm::dot(p.normal, in.toLight);
  t.attenuation = std::isinf(in.distance) ? 1.0f : 1.0f / (in.distance * in.distance);
  t.cone = l.type == LightType::Spot ? spotCone(l, -in.toLight) : 1.0f;
  if (t.nDotL <= 0.0f || in.falloff <= 0.0f) return t;
  Path path{rng};
  t.visibility = shader.visibility(h, l, in, path);
  float k = in.falloff * t.visibility;
  t.diffuse = p.albedo * t.nDotL * l.color * k;
  bool phong = p.technique == Technique::Phong || p.technique == Technique::BlinnPhong ||
               p.technique == Technique::NormalMap;
  if (!phong) return t;
  float sp =
      specularFactor(p.technique == Technique::BlinnPhong, p.normal, t.L, p.view, m.shininess);
  t.specular = m.specular * sp * l.specular * k;
  return t;
}

}  // namespace

Result<PixelProbe> probePixel(const Scene& scene, int width, int height, int x, int y) {
  World world;
  if (auto r = world.build(scene); !r) return r.error();
  return probePixel(scene, world, width, height, x, y);
}

Result<PixelProbe> probePixel(const Scene& scene, const World& world, int width, int height, int x,
                              int y) {
  if (width < 1 || height < 1 || x < 0 || y < 0 || x >= width || y >= height)
    return makeError("pixel {},{}: expected 0..{} and 0..{} in a {}x{} picture", x, y, width - 1,
                     height - 1, width, height);
  Shader shader(scene, world);
  Ray ray = pixelRay(scene, width, height, x, y);
  Hit h;
  PixelProbe p;
  p.view = -ray.direction;
  if (!world.intersect(ray, h)) return p;
  const Material& m = *h.surface->material;
  p.hit = true;
  p.node = h.surface->node;
  p.material = h.surface->materialIndex;
  p.technique = tracedAs(m);
  p.position = h.p;
  p.geometric = h.geometric;
  p.normal = shader.shadingNormal(h, p.technique);
  p.albedo = m.color;
  if (m.texture >= 0) p.albedo *= sampleTexture(scene.textures[size_t(m.texture)], h.uv);
  if (p.technique != Technique::PlanarMirror && p.technique != Technique::Fur)
    p.albedo *= glm::vec3(h.color);
  bool lit = p.technique != Technique::EnvironmentMap && p.technique != Technique::PlanarMirror;
  if (lit && p.technique != Technique::Diffuse) p.ambient = scene.ambient * p.albedo;
  p.direct = p.ambient;
  Pcg32 rng(uint64_t(y) * uint64_t(width) + uint64_t(x));
  std::vector<Light> exposed = exposedLights(scene.lights, scene.exposure);
  int seen = 0;
  for (size_t i = 0; i < scene.lights.size() && lit; ++i) {
    if (!scene.lights[i].enabled) continue;
    if (seen >= kMaxLights || (p.technique == Technique::Diffuse && seen > 0)) break;
    LightTerms t = terms(shader, h, p, m, exposed[size_t(seen++)], rng);
    t.light = int(i);
    p.direct += t.diffuse + t.specular;
    p.lights.push_back(t);
  }
  return p;
}

std::vector<std::string> describeProbe(const PixelProbe& p) {
  auto v3 = [](glm::vec3 v) { return fmt::format("({:.4f}, {:.4f}, {:.4f})", v.x, v.y, v.z); };
  if (!p.hit) return {"the background"};
  std::vector<std::string> lines = {
      fmt::format("node '{}', material {}, {}", p.node, p.material, techniqueName(p.technique)),
      fmt::format("  position {}  normal {}  geometric {}  view {}", v3(p.position), v3(p.normal),
                  v3(p.geometric), v3(p.view)),
      fmt::format("  albedo {}  ambient {}", v3(p.albedo), v3(p.ambient))};
  for (const LightTerms& t : p.lights) {
    lines.push_back(fmt::format(
        "  light {}: L {} distance {:.4f} N.L {:.4f} 1/d^2 {:.5f} cone {:.3f} visible {:.3f}",
        t.light, v3(t.L), t.distance, t.nDotL, t.attenuation, t.cone, t.visibility));
    lines.push_back(
        fmt::format("           diffuse {} specular {}", v3(t.diffuse), v3(t.specular)));
  }
  lines.push_back(fmt::format("  direct light (ambient + the terms) {}", v3(p.direct)));
  return lines;
}

namespace {

using Json = nlohmann::ordered_json;

Json vec(glm::vec3 v) {
  return Json::array({v.x, v.y, v.z});
}

Json valueJson(const PixelValue& v) {
  return {{"linear", vec(v.linear)}, {"srgb", Json::array({v.srgb.x, v.srgb.y, v.srgb.z})}};
}

// The watched value's components; JSON has no NaN or infinity: "NaN", "Inf", "-Inf".
Json watchedJson(const ProbeReport::Watched& w) {
  Json value = Json::array();
  for (int k = 0; k < std::min(w.components, 3); ++k) {
    float v = w.value[k];
    value.push_back(std::isfinite(v) ? Json(v)
                                     : Json(std::isnan(v) ? "NaN"
                                            : v > 0       ? "Inf"
                                                          : "-Inf"));
  }
  return value;
}

}  // namespace

PixelValue pixelValue(const Image8& image, const ImageF* linear, int x, int y) {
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

std::string probeReportJson(const ProbeReport& r) {
  const PixelProbe& p = r.terms;
  Json j = {{"pixel", Json::array({r.pixel.x, r.pixel.y})},
            {"size", Json::array({r.size.x, r.size.y})},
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
  j["raster"] = valueJson(r.raster);
  if (r.tracer) {
    j["tracer"] = valueJson(*r.tracer);
    j["difference"] = vec(r.tracer->linear - r.raster.linear);
    j["flip"] = r.flip;
  } else {
    j["tracer"] = nullptr;
    j["tracer_error"] = r.tracerError;
    j["difference"] = nullptr;
    j["flip"] = nullptr;
  }
  if (r.watched)
    j["watch"] = {{"file", r.watched->watch.file},
                  {"line", r.watched->watch.line},
                  {"expression", r.watched->watch.expression},
                  {"ran", r.watched->components > 0},
                  {"value", watchedJson(*r.watched)}};
  return j.dump(2);
}

std::vector<std::string> describeProbeReport(const ProbeReport& r) {
  auto v3 = [](glm::vec3 v) { return fmt::format("({:.4f}, {:.4f}, {:.4f})", v.x, v.y, v.z); };
  std::vector<std::string> lines = describeProbe(r.terms);
  lines.front() = fmt::format("pixel {},{}: {}", r.pixel.x, r.pixel.y, lines.front());
  lines.push_back(fmt::format("  raster {} sRGB ({}, {}, {})", v3(r.raster.linear), r.raster.srgb.x,
                              r.raster.srgb.y, r.raster.srgb.z));
  if (r.tracer) {
    lines.push_back(fmt::format("  tracer {} sRGB ({}, {}, {})", v3(r.tracer->linear),
                                r.tracer->srgb.x, r.tracer->srgb.y, r.tracer->srgb.z));
    lines.push_back(fmt::format("  difference {}  FLIP {:.4f}",
                                v3(r.tracer->linear - r.raster.linear), r.flip));
  } else {
    lines.push_back(fmt::format("  tracer: {}", r.tracerError));
  }
  if (r.watched)
    lines.push_back(r.watched->components == 0
                        ? fmt::format("  watch {}: the line did not run for this pixel",
                                      r.watched->watch.expression)
                        : fmt::format("  watch {} = {}", r.watched->watch.expression,
                                      watchedJson(*r.watched).dump()));
  return lines;
}

}  // namespace shadelab
