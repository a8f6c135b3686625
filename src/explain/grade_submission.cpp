// One submission of `shadelab grade` (explain/grade_submission.h): what it is (a scene file, or
// a shader in the reference's technique), rendered as the reference is, compared, checked,
// traced where asked.
#include "explain/grade_submission.h"

#include <cmath>
#include <ctime>
#include <filesystem>

#include <fmt/format.h>

#include "base/file.h"
#include "base/shader_source.h"
#include "compare/metrics.h"
#include "explain/brdf_eval.h"
#include "explain/check.h"
#include "explain/frames.h"
#include "explain/grade_probe.h"
#include "explain/shaded_trace.h"
#include "gpu/context.h"
#include "raster/pass_records.h"
#include "scenefile/scene_file.h"
#include "trace/tracer.h"

namespace shadelab {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

bool endsWith(const std::string& s, std::initializer_list<const char*> exts) {
  for (const char* e : exts)
    if (s.size() > std::string_view(e).size() && s.ends_with(e)) return true;
  return false;
}

// What a submission's folder holds.
struct Submission {
  std::string folder, name;
  std::string scene;             // a scene file, or
  std::string fragment, vertex;  // a shader in the reference's technique
};

Result<Submission> findSubmission(const std::string& folder) {
  Submission s{.folder = fs::absolute(folder).lexically_normal().string()};
  s.name = fs::path(s.folder).filename().string();
  std::vector<std::string> scenes, fragments, vertices;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(s.folder, ec)) {
    std::string p = e.path().string();
    if (!within(s.folder, p)) return makeError("{}: a link out of the submission's folder", p);
    if (!e.is_regular_file()) continue;
    if (endsWith(p, {".json"})) scenes.push_back(p);
    if (endsWith(p, {".frag", ".fs", ".brdf"})) fragments.push_back(p);
    if (endsWith(p, {".vert", ".vs"})) vertices.push_back(p);
  }
  if (ec) return makeError("{}: cannot list the folder: {}", s.folder, ec.message());
  if (scenes.size() > 1) return makeError("{}: more than one scene file", s.folder);
  if (scenes.size() == 1) {
    s.scene = scenes[0];
    return s;
  }
  if (fragments.size() != 1)
    return makeError(
        "{}: expected a scene file, or one fragment shader (.frag, or .brdf), found {}", s.folder,
        fragments.size());
  if (vertices.size() > 1) return makeError("{}: more than one vertex shader", s.folder);
  s.fragment = fragments[0];
  if (!vertices.empty()) s.vertex = vertices[0];
  return s;
}

// Every file a shader pulls in lies in the submission's folder or the lab's shaders.
Result<void> confineShader(const std::string& file, const std::string& folder,
                           const std::string& shaderDir) {
  const ShaderFiles& disk = diskShaderFiles();
  std::string outside;
  ShaderFiles confined{.exists =
                           [&](const std::string& p) {
                             if (!disk.exists(p)) return false;
                             if (within(folder, p) || within(shaderDir, p)) return true;
                             if (outside.empty()) outside = p;
                             return false;
                           },
                       .read = disk.read,
                       .identity = disk.identity};
  if (!within(folder, file)) return makeError("{}: outside the submission's folder", file);
  auto source = loadShaderSource(shaderDir, file, confined);
  if (!outside.empty())
    return makeError("{}: includes {}, outside the submission's folder", file, outside);
  if (!source) return source.error();
  return {};
}

// A scene as graded: what poses it frame by frame (grade --frames), and the scene as built.
struct Sequence {
  std::shared_ptr<const SceneSpec> spec;
  Params params;
  Scene scene;
};

Result<Sequence> referenceScene(const GradeDesc& o) {
  auto spec = openScene(o.reference);
  if (!spec) return spec.error();
  auto built = buildSceneWithSets(**spec, {}, o.time);
  if (!built) return built.error();
  return Sequence{*spec, std::move(built->params), std::move(built->scene)};
}

// A scene-file submission: its scene as built, its shaders kept inside its folder, and the
// shader `check` judges (a custom material traced as the technique, or the technique's own
// with shaders of its own: a fur material's).
Result<Sequence> sceneSubmission(const GradeDesc& o, const Submission& s,
                                 const std::string& shaderDir, std::vector<CheckedShader>& checks) {
  auto technique = parseTechnique(o.as);
  auto spec = loadSceneFile(s.scene, s.folder);
  if (!spec) return spec.error();
  auto built = buildSceneWithSets(*spec, {}, o.time);
  if (!built) return built.error();
  Sequence sequence{std::make_shared<const SceneSpec>(std::move(*spec)), std::move(built->params),
                    std::move(built->scene)};
  for (const Material& m : sequence.scene.materials) {
    for (const std::string* f : {&m.fragmentShader, &m.vertexShader})
      if (!f->empty() && *f != kCustomVertexShader)
        if (auto r = confineShader(*f, s.folder, shaderDir); !r) return r.error();
    if (o.as == "brdf" && checks.empty() && m.technique == Technique::Custom &&
        onSurfaceEntry(shaderDir, m))
      checks.push_back(
          {.technique = Technique::Custom, .fragment = m.fragmentShader, .brdf = true});
    bool mine = technique && ((m.technique == Technique::Custom && m.traceAs == *technique) ||
                              (m.technique == *technique && !m.fragmentShader.empty()));
    if (mine && checkable(*technique) && checks.empty())
      checks.push_back({.technique = *technique,
                        .fragment = m.fragmentShader,
                        .vertex = m.vertexShader == kCustomVertexShader ? "" : m.vertexShader});
  }
  for (const ScreenPass& p : sequence.scene.passes)
    if (auto r = confineShader(p.fragment, s.folder, shaderDir); !r) return r.error();
  return sequence;
}

// A brdf submission (an entry-point shader or a .brdf): the reference with it in every custom
// material's place that is on the surface entry point, its uniforms kept.
Result<Sequence> brdfSubmission(const GradeDesc& o, const Submission& s,
                                const std::string& shaderDir, std::vector<CheckedShader>& checks) {
  if (!s.vertex.empty()) return makeError("{}: a brdf submission has no vertex shader", s.vertex);
  if (auto r = confineShader(s.fragment, s.folder, shaderDir); !r) return r.error();
  auto sequence = referenceScene(o);
  if (!sequence) return sequence.error();
  int replaced = 0;
  for (Material& m : sequence->scene.materials)
    if (m.technique == Technique::Custom && onSurfaceEntry(shaderDir, m)) {
      m.fragmentShader = s.fragment;
      ++replaced;
    }
  if (replaced == 0)
    return makeError(
        "the reference {} has no custom material on the surface entry point for a "
        "brdf to replace",
        o.reference);
  checks.push_back({.technique = Technique::Custom, .fragment = s.fragment, .brdf = true});
  return sequence;
}

// A shader submission: the reference with its shader in the technique's place.
Result<Sequence> shaderSubmission(const GradeDesc& o, const Submission& s,
                                  const std::string& shaderDir,
                                  std::vector<CheckedShader>& checks) {
  if (o.as == "brdf") return brdfSubmission(o, s, shaderDir, checks);
  auto technique = parseTechnique(o.as);
  if (!technique || *technique == Technique::Custom)
    return makeError(
        "a shader submission replaces a technique: grade needs --as (diffuse, "
        "phong, blinn-phong, normalmap, envmap, fur or brdf)");
  for (const std::string* f : {&s.fragment, &s.vertex})
    if (!f->empty())
      if (auto r = confineShader(*f, s.folder, shaderDir); !r) return r.error();
  auto sequence = referenceScene(o);
  if (!sequence) return sequence.error();
  int replaced = 0;
  for (Material& m : sequence->scene.materials)
    if (m.technique == *technique) {
      m.fragmentShader = s.fragment;
      m.vertexShader = s.vertex;
      ++replaced;
    }
  if (replaced == 0)
    return makeError("the reference {} has no {} material to replace", o.reference, o.as);
  if (checkable(*technique))
    checks.push_back({.technique = *technique, .fragment = s.fragment, .vertex = s.vertex});
  return sequence;
}

// FLIP (with its heat map), PSNR and SSIM of the render against the reference, into the row;
// the pixel where FLIP is largest.
Result<glm::ivec2> compareTo(const Image8& reference, GradedSubmission& g) {
  auto flip = computeFlip(reference, g.render);
  if (!flip) return flip.error();
  g.heat = flipHeatMap(flip->errors);
  glm::ivec2 worst(0);
  for (int y = 0; y < flip->errors.height; ++y)
    for (int x = 0; x < flip->errors.width; ++x)
      if (*flip->errors.at(x, y) > *flip->errors.at(worst.x, worst.y)) worst = {x, y};
  auto psnr = computePsnr(reference, g.render);
  auto ssim = computeSsim(reference, g.render);
  g.row["flip"] = flip->mean;
  g.row["flip_max"] = flip->max;
  g.row["psnr"] = psnr && std::isfinite(*psnr) ? Json(*psnr) : Json(nullptr);
  g.row["ssim"] = ssim ? Json(*ssim) : Json(nullptr);
  return flip->max > 0.0f ? worst : glm::ivec2(-1);  // -1: the pictures do not differ
}

// `check` of the shader, its properties into the row; whether every one passed.
Result<bool> checkProperties(const CheckedShader& shader, const GradeDesc& o, Json& row) {
  auto context = createHeadlessContext({});
  if (!context) return context.error();
  auto report =
      shader.brdf
          ? checkBrdf(shader.fragment, {}, o.shaderDir)
          : checkShader(shader, {.shaderDir = o.shaderDir, .size = 48, .imagesDir = o.imagesDir});
  if (!report) return report.error();
  for (const PropertyResult& p : report->properties) {
    row["properties"].push_back({{"name", p.name},
                                 {"holds", p.statement},
                                 {"status", statusName(p.status)},
                                 {"mistake", p.mistake},
                                 {"where", p.where},
                                 {"compared", p.compared},
                                 {"off", p.off}});
    if (p.status == PropertyStatus::Failed) row["failed"].push_back(p.name);
  }
  return report->passed();
}

}  // namespace

Result<GradedSubmission> gradeSubmission(const GradeDesc& o, const std::string& folder,
                                         const Image8& reference) {
  auto found = findSubmission(folder);
  if (!found) return found.error();
  const Submission& s = *found;
  const std::string& shaderDir = o.shaderDir;
  glm::ivec2 size = o.size;
  GradedSubmission g;
  g.row = {{"submission", s.name}, {"kind", s.scene.empty() ? "shader" : "scene"}};
  std::vector<CheckedShader> checks;
  auto sequence = s.scene.empty() ? shaderSubmission(o, s, shaderDir, checks)
                                  : sceneSubmission(o, s, shaderDir, checks);
  if (!sequence) return sequence.error();
  Scene& scene = sequence->scene;
  {  // before any draw without the guard: on a GPU an endless loop hangs it
    auto context = createHeadlessContext({});
    if (!context) return context.error();
    auto looped = loopedPixels(scene, size, shaderDir);
    if (!looped) return looped.error();
    if (*looped > 0) return makeError("{}", endlessLoop(*looped));
  }
  auto render = rasterizeFrames({.spec = sequence->spec.get(),
                                 .params = &sequence->params,
                                 .scene = scene,
                                 .time = o.time,
                                 .frames = o.frames,
                                 .fps = o.fps,
                                 .size = size,
                                 .shaderDir = shaderDir,
                                 .eachFrame = o.frames > 1 ? o.eachFrame : nullptr});
  if (!render) return render.error();
  g.render = std::move(*render);
  auto worst = compareTo(reference, g);
  if (!worst) return worst.error();
  bool passed = g.row["flip"].get<float>() <= o.flipMax;
  g.row["properties"] = Json::array();
  g.row["failed"] = Json::array();
  if (!checks.empty()) {
    auto held = checkProperties(checks[0], o, g.row);
    if (!held) return held.error();
    passed = passed && *held;
  }
  if (o.frames > 1)  // the frame graded, for the trace and the probe: the last of --frames
    advanceFrame(*sequence->spec, sequence->params, scene, o.time, o.frames - 1, o.fps,
                 std::time(nullptr));
  if (worst->x >= 0) probeWorst(scene, g, *worst, o);
  if (o.trace) {
    // A custom material shaded with its own shader (explain/shaded_trace.h), its files confined
    // above as the raster's were.
    auto traced = traceShaded(scene, {.width = size.x, .height = size.y, .spp = 16}, shaderDir);
    if (!traced) return traced.error();
    auto vs = computeFlip(traced->image, g.render);
    if (!vs) return vs.error();
    g.row["flip_trace"] = vs->mean;
  }
  g.row["passed"] = passed;
  return g;
}

}  // namespace shadelab
