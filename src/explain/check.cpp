// `check` (explain/check.h): each property's scene drawn with the shader and traced, compared
// on the subject; the loop guard before any unguarded draw; the report as JSON and as lines.
#include "explain/check.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/brdf_file.h"
#include "base/file.h"
#include "base/image_io.h"
#include "base/shader_params.h"
#include "explain/instrument.h"
#include "explain/property.h"
#include "explain/shaded_trace.h"
#include "gpu/query.h"
#include "raster/renderer.h"
#include "trace/tracer.h"

namespace shadelab {

using checking::Frame;
using checking::Property;

const char* statusName(PropertyStatus status) {
  return status == PropertyStatus::Passed   ? "passed"
         : status == PropertyStatus::Failed ? "failed"
                                            : "not judged";
}

bool CheckReport::passed() const {
  return std::none_of(properties.begin(), properties.end(),
                      [](const PropertyResult& p) { return p.status != PropertyStatus::Passed; });
}

namespace checking {

std::vector<Property> allProperties() {
  std::vector<Property> all;
  for (auto family :
       {lightingProperties, normalMapProperties, environmentProperties, furProperties})
    for (Property& p : family()) all.push_back(std::move(p));
  return all;
}

}  // namespace checking

namespace {

// The shader's annotated Params at their defaults, as the scenes' materials feed them.
Result<std::map<std::string, UniformValue>> annotatedDefaults(const CheckedShader& shader) {
  std::map<std::string, UniformValue> uniforms;
  if (shader.fragment.empty()) return uniforms;
  auto file = readTextFile(shader.fragment);
  if (!file) return file.error();
  auto text = annotationText(*file, shader.fragment);  // a .brdf's parameter block, as uniforms
  if (!text) return text.error();
  auto annotated = annotatedUniforms(*text, shader.fragment);
  if (!annotated) return annotated.error();
  for (const ShaderParam& a : *annotated)
    std::visit(
        [&](const auto& v) {
          if constexpr (!std::is_same_v<std::decay_t<decltype(v)>, std::string>)
            uniforms[a.uniform] = v;
        },
        a.param.defaultValue);
  return uniforms;
}

// The properties among `after` that did not pass.
std::vector<std::string> unmetBefore(const Property& p, const CheckReport& report) {
  std::vector<std::string> unmet;
  for (const char* r : p.after)
    for (const PropertyResult& done : report.properties)
      if (done.name == r && done.status != PropertyStatus::Passed) unmet.push_back(r);
  return unmet;
}

// Both pictures of `scene`, and the subject's pixels; the pictures saved where asked.
Result<Frame> drawBoth(Renderer& renderer, const Scene& scene, const CheckDesc& desc,
                       const char* name, std::vector<std::string>& warnings) {
  if (auto r = renderer.upload(scene); !r) return r.error();
  for (const std::string& w : renderer.warnings())
    if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
  renderer.render(scene);
  Frame f{.size = desc.size, .raster = renderer.readback()};
  // A brdf's plumbing: its own shader on the tracer's hits too, so that only the entry point's
  // lights, cones and shadows can differ.
  TraceDesc d{.width = desc.size, .height = desc.size, .centres = true, .maxDepth = 4};
  auto traced = hasShadedMaterials(scene, desc.shaderDir) ? traceShaded(scene, d, desc.shaderDir)
                                                          : traceScene(scene, d);
  if (!traced) return traced.error();
  f.traced = std::move(traced->image);
  if (auto r = checking::findSubject(scene, f); !r) return r.error();
  if (!desc.imagesDir.empty()) {
    std::string base = desc.imagesDir + "/" + name;
    if (!savePng(f.raster, base + ".shader.png") || !savePng(f.traced, base + ".reference.png"))
      return makeError("{}: cannot write the property's pictures there", desc.imagesDir);
  }
  return f;
}

// The subject's pixels compared; failed where more than kCheckOffShare of them are off.
void judge(const Property& p, const Frame& f, const Scene& scene, PropertyResult& result) {
  for (int y = 0; y < f.size; ++y)
    for (int x = 0; x < f.size; ++x) {
      if (!f.judged[size_t(y * f.size + x)]) continue;
      ++result.compared;
      result.off += checking::codeDifference(f, x, y) > kCheckTolerance;
    }
  if (result.off <= std::max(2, int(kCheckOffShare * float(result.compared)))) return;
  result.status = PropertyStatus::Failed;
  std::string named = p.diagnose ? p.diagnose(f, scene) : "";
  result.mistake = named.empty() ? p.mistake : named;
  result.where =
      fmt::format("{} of {} pixels off; {}", result.off, result.compared, checking::worst(f));
}

// `check --as brdf`'s plumbing: what the entry point does with the brdf's light.
bool plumbing(const CheckedShader& shader, const Property& p) {
  static const std::vector<std::string> kPlumbing = {"falloff", "spot", "directional", "shadow"};
  return std::find(kPlumbing.begin(), kPlumbing.end(), p.name) != kPlumbing.end() && shader.brdf &&
         shader.technique == Technique::Custom;
}

Result<void> checkDescValid(const CheckedShader& shader, const CheckDesc& desc) {
  if (!checkable(shader.technique) && !(shader.brdf && shader.technique == Technique::Custom))
    return makeError(
        "check --as {}: expected diffuse, phong, blinn-phong, normalmap, envmap or fur",
        techniqueName(shader.technique));
  if (desc.size < 16 || desc.size > 1024)
    return makeError("check size {}: expected 16 to 1024 pixels", desc.size);
  return {};
}

}  // namespace

Result<uint64_t> loopedPixels(Scene scene, glm::ivec2 size, const std::string& shaderDir) {
  scene.shadows = false;
  scene.environment = Environment{};
  auto renderer = Renderer::create({.shaderDir = shaderDir,
                                    .width = size.x,
                                    .height = size.y,
                                    .msaa = 1,
                                    .instruments = {loopGuardInstrument(kLoopLimit)}});
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(scene); !r) return r.error();
#ifdef __EMSCRIPTEN__
  // ES counts no samples, only whether any passed: 1 for any (endlessLoop says no number).
  Query samples = Query::create(GL_ANY_SAMPLES_PASSED);
#else
  Query samples = Query::create(GL_SAMPLES_PASSED);
#endif
  samples.begin();
  renderer->render(scene);
  samples.end();
  return samples.result();
}

std::string endlessLoop(uint64_t pixels) {
  return fmt::format(
      "an endless loop: {} ran more than {} loop iterations in one invocation (llvmpipe ends such "
      "a loop at its cap; a GPU hangs or resets)",
      kGlEs ? std::string("pixels") : fmt::format("{} pixels", pixels), kLoopLimit);
}

bool checkable(Technique technique) {
  return checking::lit(technique);
}

std::vector<std::string> checkPropertyNames(Technique technique) {
  std::vector<std::string> names;
  for (const Property& p : checking::allProperties())
    if (p.applies(technique)) names.push_back(p.name);
  return names;
}

Result<CheckReport> checkShader(const CheckedShader& shader, const CheckDesc& desc) {
  if (auto valid = checkDescValid(shader, desc); !valid) return valid.error();
  auto renderer = Renderer::create(
      {.shaderDir = desc.shaderDir, .width = desc.size, .height = desc.size, .msaa = 1});
  if (!renderer) return renderer.error();
  CheckReport report{.technique = shader.technique};
  auto uniforms = annotatedDefaults(shader);
  if (!uniforms) return uniforms.error();
  checking::Maker maker{shader.technique, shader, std::move(*uniforms)};
  for (const Property& p : checking::allProperties()) {
    bool applies = shader.brdf ? plumbing(shader, p) : p.applies(shader.technique);
    if (!applies || (desc.lectureOnly && !p.lecture)) continue;
    PropertyResult result{.name = p.name, .statement = p.statement};
    if (std::vector<std::string> unmet = unmetBefore(p, report); !unmet.empty()) {
      result.status = PropertyStatus::NotJudged;
      result.mistake = fmt::format("not judged until {} passes", fmt::join(unmet, " and "));
      report.properties.push_back(std::move(result));
      continue;
    }
    Scene scene = checking::albedoInTextures(p.scene(maker));
    if (report.properties.empty()) {  // before any draw without the guard (a GPU would hang)
      auto looped = loopedPixels(scene, {desc.size, desc.size}, desc.shaderDir);
      if (!looped) return looped.error();
      if (*looped > 0) {
        report.properties.push_back({.name = "loops-end",
                                     .statement = "every loop ends",
                                     .status = PropertyStatus::Failed,
                                     .mistake = endlessLoop(*looped)});
        return report;
      }
    }
    auto frame = drawBoth(*renderer, scene, desc, p.name, report.warnings);
    if (!frame) return frame.error();
    judge(p, *frame, scene, result);
    report.properties.push_back(std::move(result));
  }
  return report;
}
std::string checkReportJson(const CheckReport& r, const CheckedShader& shader) {
  using Json = nlohmann::ordered_json;
  Json props = Json::array();
  for (const PropertyResult& p : r.properties) {
    Json j = {{"name", p.name},
              {"holds", p.statement},
              {"status", statusName(p.status)},
              {"compared", p.compared},
              {"off", p.off}};
    if (!p.mistake.empty()) j["mistake"] = p.mistake;
    if (!p.where.empty()) j["where"] = p.where;
    if (p.value) j["value"] = std::isfinite(*p.value) ? Json(*p.value) : Json(nullptr);
    if (p.worst)
      j["worst"] = {{"L", {p.worst->first.x, p.worst->first.y, p.worst->first.z}},
                    {"V", {p.worst->second.x, p.worst->second.y, p.worst->second.z}}};
    props.push_back(j);
  }
  Json out = {{"shader", shader.fragment},
              {"vertex", shader.vertex},
              {"as", r.as.empty() ? std::string(techniqueName(r.technique)) : r.as},
              {"passed", r.passed()},
              {"properties", props},
              {"warnings", r.warnings}};
  if (!r.detailsJson.empty()) out["details"] = Json::parse(r.detailsJson);
  return out.dump(2);
}

std::vector<std::string> describeCheckReport(const CheckReport& r, const std::string& fragment) {
  std::vector<std::string> lines;
  int held = 0;
  for (const PropertyResult& p : r.properties) {
    const char* status = p.status == PropertyStatus::Passed   ? "pass"
                         : p.status == PropertyStatus::Failed ? "FAIL"
                                                              : "skip";
    lines.push_back(fmt::format("{} {}: {}", status, p.name, p.statement));
    held += p.status == PropertyStatus::Passed;
    if (!p.mistake.empty()) lines.push_back("     " + p.mistake);
    if (!p.where.empty()) lines.push_back("     " + p.where);
  }
  lines.push_back(fmt::format("{}: {} of {} properties hold as {}", fragment, held,
                              r.properties.size(),
                              r.as.empty() ? techniqueName(r.technique) : r.as.c_str()));
  return lines;
}

}  // namespace shadelab
