// The BRDF lab's subject (docs/explain.md, "The BRDF lab"): any brdf the lab runs — an
// entry-point fragment shader, a BRDF Explorer .brdf file, or the built-in phong or blinn-phong
// — on a material in a scene of its own, and its values over direction pairs computed by the
// driver: the material's own shader, run by the tracer's records pass (raster/pass_records.h) on
// one record a pair, so that they are the values the rasterizer's shader computes.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/hit_records.h"
#include "builtin/scene_spec.h"
#include "explain/brdf_analysis.h"
#include "explain/check.h"
#include "raster/renderer.h"

namespace shadelab {

// The scenes a brdf is shown in: a unit sphere under one directional light (the lit sphere, and
// the evaluator's), or the teapot under it with shadows (the traced view).
enum class BrdfStage { Sphere, Teapot };

// FILE (or phong, blinn-phong) on the material "brdf": its Params are the shader's annotated
// uniforms (a .brdf's parameter block) and the material's material.color, material.specular and
// material.shininess; the light has color 1 and exposure 1, so brdf(s, l) is the lab's value
// under a unit light. Fails with one line where the file does not exist.
Result<SceneSpec> brdfSceneSpec(const std::string& fileOrTechnique, BrdfStage stage);
// The technique names the lab takes as a brdf, and whether `s` is one.
bool isBuiltinBrdf(const std::string& s);

class BrdfEvaluator {
 public:
  // Needs a current GL context. `scene`: a built brdfSceneSpec(..., Sphere). Fails where the
  // shader does not compile, or is not on the surface entry point (no brdf to evaluate).
  static Result<std::unique_ptr<BrdfEvaluator>> create(const Scene& scene,
                                                       const std::string& shaderDir,
                                                       const std::string& name);
  // The lab's brdf(s, l) for each pair: N, X, Y the lab's frame, uv (0.5, 0.5), a white
  // vertex color, the light's L with d2 = 1, cone and visibility 1.
  Result<void> evaluate(const std::vector<DirectionPair>& pairs, std::vector<glm::vec3>& out);
  BrdfFunction function() {
    return [this](const std::vector<DirectionPair>& p, std::vector<glm::vec3>& o) {
      return evaluate(p, o);
    };
  }
  const Scene& scene() const { return scene_; }
  Renderer& renderer() { return *renderer_; }
  // What the driver said that is not an error (unfed uniforms, the records pass's notes).
  std::vector<std::string> warnings() const;

 private:
  BrdfEvaluator() = default;
  Scene scene_;
  std::optional<Renderer> renderer_;
  std::unique_ptr<RecordShader> shader_;
  std::vector<glm::vec4> texels_;
  std::vector<std::string> fileWarnings_;  // a .brdf's parser's (a '#' line in its shader)
};

// A brdf opened for the lab: its sphere scene built with `sets`, and its evaluator. Needs a
// current GL context.
struct BrdfSubject {
  SceneSpec spec;
  BuiltScene built;
  std::unique_ptr<BrdfEvaluator> evaluator;
  std::vector<std::string> params;  // its own Params and the material's, "name=value"
};
Result<BrdfSubject> openBrdf(const std::string& file, const std::vector<std::string>& sets,
                             const std::string& shaderDir);

// `check FILE --as brdf`: the brdf's five properties as check's report, the warnings, and the
// whole `brdf --json` object as its detailsJson. Needs a current GL context.
Result<CheckReport> checkBrdf(const std::string& file, const std::vector<std::string>& sets,
                              const std::string& shaderDir, const BrdfAnalysisDesc& desc = {});

}  // namespace shadelab
