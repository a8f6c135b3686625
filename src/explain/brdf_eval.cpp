// The BRDF lab's scenes, written as scene files so that the shader's Params, --set and the
// material's fields go the way every scene file's do, and its evaluator over the records pass.
#include "explain/brdf_eval.h"

#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/brdf_file.h"
#include "explain/brdf_report.h"
#include "scenefile/scene_file.h"

namespace shadelab {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// The material's own Params: an entry-point shader reads s.albedo, specularColor and shininess;
// kd + ks = 1 by default, the textbook's split of the energy.
Json materialParams() {
  return Json::array(
      {{{"name", "material.color"},
        {"type", "color"},
        {"default", {0.8, 0.8, 0.8}},
        {"min", 0},
        {"max", 1},
        {"description", "the material's diffuse color (s.albedo, with a white texture)"}},
       {{"name", "material.specular"},
        {"type", "color"},
        {"default", {0.2, 0.2, 0.2}},
        {"min", 0},
        {"max", 1},
        {"description", "the material's specular color (specularColor)"}},
       {{"name", "material.shininess"},
        {"type", "float"},
        {"default", 32},
        {"min", 0},
        {"max", 100000},
        {"description", "the material's specular exponent (shininess)"}}});
}

Json brdfMaterial(const std::string& file) {
  Json m = {{"color", "$material.color"},
            {"specular", "$material.specular"},
            {"shininess", "$material.shininess"}};
  if (isBuiltinBrdf(file)) {
    m["technique"] = file;
  } else {
    m["technique"] = "custom";
    m[file.ends_with(".brdf") ? "brdf" : "fragment"] =
        fs::absolute(file).lexically_normal().string();
  }
  return m;
}

Json stageScene(BrdfStage stage) {
  if (stage == BrdfStage::Sphere)
    return {
        {"camera", {{"eye", {0, 0, 3.2}}, {"target", {0, 0, 0}}, {"fov", 0.75}}},
        {"meshes", {{"sphere", {{"shape", "sphere"}, {"slices", 96}, {"stacks", 48}}}}},
        {"nodes", Json::array({{{"name", "sphere"}, {"mesh", "sphere"}, {"material", "brdf"}}})},
        {"lights", Json::array({{{"type", "directional"},
                                 {"direction", {0.5, -0.5, -0.7}},
                                 {"color", {1, 1, 1}},
                                 {"specular", {1, 1, 1}}}})},
        {"ambient", {0, 0, 0}}};
  return {{"camera", {{"eye", {0, 4.6, 8.8}}, {"target", {0, 1.3, 0}}, {"fov", 0.62}}},
          {"shadows", true},
          {"meshes", {{"teapot", {{"shape", "teapot"}}}}},
          {"nodes", Json::array({{{"name", "teapot"}, {"mesh", "teapot"}, {"material", "brdf"}}})},
          {"lights", Json::array({{{"type", "directional"},
                                   {"direction", {0.6, -1, -0.5}},
                                   {"color", {1, 1, 1}},
                                   {"specular", {1, 1, 1}}}})},
          {"ambient", {0.03, 0.03, 0.03}}};
}

void fill(std::vector<glm::vec4>& texels, size_t at, const DirectionPair& p) {
  glm::vec4* r = &texels[at];
  r[SHADELAB_RECORD_POSITION] = {0.0f, 0.0f, 0.0f, 1.0f};
  r[SHADELAB_RECORD_NORMAL] = {0.0f, 0.0f, 1.0f, 0.5f};
  r[SHADELAB_RECORD_VIEW] = {p.V, 0.5f};
  r[SHADELAB_RECORD_TANGENT] = {1.0f, 0.0f, 0.0f, 1.0f};
  r[SHADELAB_RECORD_COLOR] = glm::vec4(1.0f);
  r[SHADELAB_RECORD_FOOTPRINT] = glm::vec4(0.0f);
  r[SHADELAB_RECORD_LIGHT(0)] = {p.L, 1.0f};
  r[SHADELAB_RECORD_SHADOW(1, 0)] = {1.0f, 1.0f, 1.0f, 1.0f};
}

// The Params a user sets on the brdf: its own and the material's, not the scene's common ones.
std::vector<std::string> ownParams(const SceneSpec& spec, const Params& params) {
  Params own;
  if (spec.declare) spec.declare(own);
  std::vector<std::string> out;
  for (const Param& p : own.list())
    if (const Param* set = params.find(p.name))
      out.push_back(p.name + "=" + formatParamValue(*set, set->value));
  return out;
}

// A driver's log of several lines as one: its first error, and how many follow.
Error oneLine(const Error& e) {
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t end; (end = e.message.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(e.message.substr(start, end - start));
  lines.push_back(e.message.substr(start));
  std::erase_if(
      lines, [](const std::string& l) { return l.find_first_not_of(" \t") == std::string::npos; });
  if (lines.size() < 2 || !lines[0].ends_with("does not compile:")) return e;
  std::string line = lines[1].substr(lines[1].find_first_not_of(" \t"));
  Error out = e;
  out.message = lines.size() > 2 ? fmt::format("{} (and {} more)", line, lines.size() - 2) : line;
  return out;
}

}  // namespace

bool isBuiltinBrdf(const std::string& s) {
  return s == "phong" || s == "blinn-phong";
}

Result<SceneSpec> brdfSceneSpec(const std::string& file, BrdfStage stage) {
  if (!isBuiltinBrdf(file) && !fs::is_regular_file(file))
    return makeError(
        "{}: no such file (expected a fragment shader on the surface entry point, a "
        ".brdf file, phong or blinn-phong)",
        file);
  Json doc = {{"shadelab", 1},
              {"description", "the BRDF lab's " +
                                  std::string(stage == BrdfStage::Sphere ? "sphere" : "teapot") +
                                  " for " + fs::path(file).filename().string()},
              {"exposure", 1},
              {"background", {0.02, 0.02, 0.025}},
              {"params", materialParams()},
              {"materials", {{"brdf", brdfMaterial(file)}}}};
  doc.update(stageScene(stage));
  std::string where = isBuiltinBrdf(file) ? fs::current_path().string()
                                          : fs::path(fs::absolute(file)).parent_path().string();
  std::string scene = (fs::path(where) / "brdf-lab.json").string();
  auto spec = parseSceneFile(doc.dump(), scene);
  if (!spec) {  // the file's own line, without the scene this writes around it
    std::string message = spec.error().message, lead = scene + ": materials.brdf.";
    size_t colon = message.starts_with(lead) ? message.find(": ", lead.size()) : std::string::npos;
    return Error{colon == std::string::npos ? message : message.substr(colon + 2)};
  }
  spec->name = fs::path(file).stem().string();
  return spec;
}

Result<std::unique_ptr<BrdfEvaluator>> BrdfEvaluator::create(const Scene& scene,
                                                             const std::string& shaderDir,
                                                             const std::string& name) {
  std::unique_ptr<BrdfEvaluator> e(new BrdfEvaluator());
  e->scene_ = scene;
  auto renderer = Renderer::create({.shaderDir = shaderDir, .width = 64, .height = 64, .msaa = 1});
  if (!renderer) return renderer.error();
  e->renderer_.emplace(std::move(*renderer));
  if (auto r = e->renderer_->upload(e->scene_); !r) return r.error();
  auto shader = e->renderer_->recordShader(e->scene_, true);
  if (!shader) return shader.error();
  if (!(*shader)->shades(0))
    return makeError(
        "{}: not on the surface entry point (it does not include "
        "common/entry.glsl), so it has no brdf(s, l) to evaluate",
        name);
  e->shader_ = std::move(*shader);
  if (name.ends_with(".brdf"))
    if (auto file = loadBrdfFile(name)) e->fileWarnings_ = file->warnings;
  return e;
}

Result<void> BrdfEvaluator::evaluate(const std::vector<DirectionPair>& pairs,
                                     std::vector<glm::vec3>& out) {
  out.resize(pairs.size());
  const int perRecord = SHADELAB_RECORD_TEXELS(1);
  for (size_t first = 0; first < pairs.size(); first += kRecordCapacity) {
    size_t count = std::min(kRecordCapacity, pairs.size() - first);
    texels_.resize(count * size_t(perRecord));
    for (size_t i = 0; i < count; ++i) fill(texels_, i * size_t(perRecord), pairs[first + i]);
    RecordBatch batch{
        .material = 0, .lights = 1, .count = count, .pieces = {{texels_.data(), count}}};
    if (auto r = shader_->shadeLight(scene_, batch, 0, shader_->colors); !r) return r.error();
    for (size_t i = 0; i < count; ++i) out[first + i] = glm::vec3(shader_->colors[i]);
  }
  return {};
}

Result<BrdfSubject> openBrdf(const std::string& file, const std::vector<std::string>& sets,
                             const std::string& shaderDir) {
  auto spec = brdfSceneSpec(file, BrdfStage::Sphere);
  if (!spec) return spec.error();
  auto built = buildSceneWithSets(*spec, sets, 0.0f);
  if (!built) return built.error();
  auto evaluator = BrdfEvaluator::create(built->scene, shaderDir, file);
  if (!evaluator) return oneLine(evaluator.error());
  std::vector<std::string> params = ownParams(*spec, built->params);
  return BrdfSubject{std::move(*spec), std::move(*built), std::move(*evaluator), std::move(params)};
}

std::vector<std::string> BrdfEvaluator::warnings() const {
  std::vector<std::string> all = fileWarnings_;
  for (const std::string& w : renderer_->warnings()) all.push_back(w);
  for (const std::string& n : shader_->notes()) all.push_back(n);
  return all;
}

Result<CheckReport> checkBrdf(const std::string& file, const std::vector<std::string>& sets,
                              const std::string& shaderDir, const BrdfAnalysisDesc& desc) {
  auto subject = openBrdf(file, sets, shaderDir);
  if (!subject) return subject.error();
  auto physics = analyzeBrdf(subject->evaluator->function(), desc);
  if (!physics) return physics.error();
  CheckReport report{.technique = Technique::Custom,
                     .properties = brdfProperties(*physics),
                     .warnings = subject->evaluator->warnings(),
                     .as = "brdf",
                     .detailsJson = brdfReportJson(*physics, file, subject->params)};
  // The entry point's plumbing around the brdf, raster against trace (explain/check.h); the
  // built-in techniques' is `check --as phong`'s.
  if (isBuiltinBrdf(file)) return report;
  std::string path = fs::absolute(file).lexically_normal().string();
  auto lit = checkShader({.technique = Technique::Custom, .fragment = path, .brdf = true},
                         {.shaderDir = shaderDir, .size = 48});
  if (!lit) return lit.error();
  for (PropertyResult& p : lit->properties) report.properties.push_back(std::move(p));
  return report;
}

}  // namespace shadelab
