// A trace with the scene's own shaders (explain/shaded_trace.h).
#include "explain/shaded_trace.h"

#include <chrono>

#include <fmt/format.h>

#include "base/shader_source.h"

#include "raster/pass_records.h"

namespace shadelab {

bool hasShadedMaterials(const Scene& scene, const std::string& shaderDir, bool builtins) {
  for (const Material& m : scene.materials) {
    if (m.technique == Technique::Custom && onSurfaceEntry(shaderDir, m)) return true;
    if (builtins && m.technique != Technique::Custom) return true;
  }
  return false;
}

TraceShading::~TraceShading() {
  shader_.reset();  // its GL objects first, then the renderer's, then the context
  renderer_.reset();
}

Result<std::unique_ptr<TraceShading>> TraceShading::create(const Scene& scene,
                                                           const std::string& shaderDir,
                                                           bool builtins) {
  std::unique_ptr<TraceShading> s(new TraceShading);
  if (!hasShadedMaterials(scene, shaderDir, builtins)) return s;
#ifndef __EMSCRIPTEN__        // the page's context is always current
  if (!Context::current()) {  // else the caller's (a window's, a test's)
    auto context = createHeadlessContext({});
    if (!context) return context.error();
    s->context_ = std::move(*context);
  }
#endif
  auto renderer = Renderer::create({.shaderDir = shaderDir, .width = 16, .height = 16, .msaa = 1});
  if (!renderer) return renderer.error();
  s->renderer_.emplace(std::move(*renderer));
  if (auto r = s->renderer_->upload(scene); !r) return r.error();
  auto shader = s->renderer_->recordShader(scene, builtins);
  if (!shader) return shader.error();
  s->shader_ = std::move(*shader);
  return s;
}

std::vector<std::string> TraceShading::notes() const {
  return shader_ ? shader_->notes() : std::vector<std::string>{};
}

namespace {

// What the records pass's programs are made from, as text: equal keys, the same programs.
std::string shadingKey(const Scene& scene, const std::string& shaderDir) {
  std::string key = scene.environment.empty() ? "sky 0\n" : "sky 1\n";
  for (const Light& l : scene.lights) key += fmt::format("light {} {}\n", l.enabled, int(l.type));
  for (const Texture& t : scene.textures)
    key += fmt::format("texture {} {}x{}x{} {}\n", t.name, t.image.width, t.image.height,
                       t.image.channels, t.srgb);
  for (const Material& m : scene.materials) {
    key += fmt::format("material {} {} {} {} {} {} {}\n", int(m.technique), m.vertexShader,
                       m.fragmentShader, m.texture, m.normalMap, m.emissiveMap,
                       m.emissive != glm::vec3(0.0f));
    if (m.technique != Technique::Custom) continue;
    if (auto source = loadShaderSource(shaderDir, m.fragmentShader)) key += source->text;
  }
  return key;
}

class ReferenceShadingCache : public ReferenceShading {
 public:
  explicit ReferenceShadingCache(std::string shaderDir) : shaderDir_(std::move(shaderDir)) {}
  Result<RecordShader*> shaderFor(const Scene& scene) override {
    std::string key = shadingKey(scene, shaderDir_);
    if (!shading_ || key != key_) {
      shading_.reset();
      auto shading = TraceShading::create(scene, shaderDir_);
      if (!shading) return shading.error();
      shading_ = std::move(*shading);
      key_ = std::move(key);
    }
    return shading_->shader();
  }
  void release() override { shading_.reset(); }

 private:
  std::string shaderDir_, key_;
  std::unique_ptr<TraceShading> shading_;
};

}  // namespace

std::unique_ptr<ReferenceShading> referenceShading(const std::string& shaderDir) {
  return std::make_unique<ReferenceShadingCache>(shaderDir);
}

Result<TraceResult> traceShaded(const Scene& scene, TraceDesc desc, const std::string& shaderDir,
                                std::vector<std::string>* notes, bool builtins) {
  auto start = std::chrono::steady_clock::now();
  auto tracer = Tracer::create(scene);
  if (!tracer) return tracer.error();
  auto shading = TraceShading::create(scene, shaderDir, builtins);
  if (!shading) return shading.error();
  desc.shader = (*shading)->shader();
  auto result = (*tracer)->trace(desc);
  if (!result) return result.error();
  if (notes) *notes = (*shading)->notes();
  result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace shadelab
