// The probe's report (explain/probe_report.h): assembled from the caller's pictures, as JSON and
// as lines.
#include "explain/probe_report.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/color.h"
#include "compare/metrics.h"

namespace shadelab {

Result<ProbeReport> assembleProbe(PixelProbe terms, const ProbeInputs& in) {
  const int x = in.pixel.x, y = in.pixel.y;
  ProbeReport report{.terms = std::move(terms), .pixel = in.pixel, .size = in.size};
  report.raster = pixelValue(*in.raster, nullptr, x, y);
  if (in.traced) {
    report.tracer = pixelValue(*in.traced, in.tracedLinear, x, y);
    auto flip = flipAt(*in.traced, *in.raster, x, y);
    if (!flip) return flip.error();
    report.flip = *flip;
  } else {
    report.tracerError = in.tracerError;
  }
  if (in.watched && in.watch && in.watched->width == in.size.x && in.watched->height == in.size.y) {
    size_t i = size_t(y) * size_t(in.size.x) + size_t(x);
    report.watched = ProbeReport::Watched{.watch = *in.watch,
                                          .components = in.watched->components[i],
                                          .value = in.watched->values[i]};
  }
  return report;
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
                        {"specular", vec(t.specular)},
                        {"brdf", p.ownShader ? vec(t.brdf) : Json(nullptr)}});
    j["lights"] = lights;
    j["direct"] = vec(p.direct);
    j["own_shader"] = p.ownShader;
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
