// The probe's terms from a material's own shader (explain/probe_shaded.h).
#include "explain/probe_shaded.h"

#include "explain/shaded_trace.h"
#include "trace/records.h"
#include "trace/shading.h"

namespace shadelab {

namespace {

// The records' shader asked for one light's brdf alone (-1: the whole shading).
class OneLight : public RecordShader {
 public:
  OneLight(RecordShader& inner, int light) : inner_(inner), light_(light) {}
  bool shades(int material) const override { return inner_.shades(material); }
  Result<void> shade(const Scene& scene, const RecordBatch& batch,
                     std::vector<glm::vec4>& out) override {
    if (light_ < 0) return inner_.shade(scene, batch, out);
    return inner_.shadeLight(scene, batch, light_, out);
  }
  Result<void> shadeLight(const Scene& scene, const RecordBatch& batch, int light,
                          std::vector<glm::vec4>& out) override {
    return inner_.shadeLight(scene, batch, light, out);
  }
  std::vector<std::string> notes() const override { return inner_.notes(); }

 private:
  RecordShader& inner_;
  int light_;
};

}  // namespace

Result<void> probeOwnShader(const Scene& scene, const std::string& shaderDir, glm::ivec2 size,
                            glm::ivec2 pixel, PixelProbe& p) {
  if (!p.hit || p.material < 0) return {};
  auto shading = TraceShading::create(scene, shaderDir);
  if (!shading) return shading.error();
  RecordShader* own = (*shading)->shader();
  if (!own) return {};
  return probeOwnShader(scene, *own, size, pixel, p);
}

Result<void> probeOwnShader(const Scene& scene, RecordShader& ownShader, glm::ivec2 size,
                            glm::ivec2 pixel, PixelProbe& p) {
  RecordShader* own = &ownShader;
  if (!p.hit || p.material < 0 || !own->shades(p.material)) return {};
  auto tracer = Tracer::create(scene);
  if (!tracer) return tracer.error();
  Shader shader(scene, (*tracer)->world());
  std::vector<char> takes(scene.materials.size(), 0);
  takes[size_t(p.material)] = 1;
  std::vector<RecordSink> hit;
  hit.emplace_back(&takes, shader.lightCount());
  Pcg32 rng(uint64_t(pixel.y) * uint64_t(size.x) + uint64_t(pixel.x));
  Path path{rng};
  path.records = &hit[0];
  Ray ray = pixelRay(scene, size.x, size.y, pixel.x, pixel.y);
  Ray above = pixelRay(scene, size.x, size.y, pixel.x, std::max(0, pixel.y - 1));
  path.spread = glm::length(above.direction - ray.direction);
  shader.radiance(ray, 1, true, path);
  if (hit[0].size() == 0) return {};
  auto shaded = [&](int light) -> Result<glm::vec3> {
    OneLight one(*own, light);
    ImageF out = ImageF::create(1, 1, 3);
    RecordStats stats;
    if (auto r = RecordSink::shade(hit, scene, one, out, stats); !r) return r.error();
    return glm::vec3(out.pixels[0], out.pixels[1], out.pixels[2]);
  };
  auto direct = shaded(-1);
  if (!direct) return direct.error();
  p.direct = *direct;
  for (size_t k = 0; k < p.lights.size(); ++k) {
    auto brdf = shaded(int(k));
    if (!brdf) return brdf.error();
    LightTerms& t = p.lights[k];
    t.brdf = *brdf;
    t.diffuse = t.brdf * t.attenuation * t.cone * t.visibility;
    t.specular = glm::vec3(0.0f);
  }
  p.ownShader = true;
  return {};
}

}  // namespace shadelab
