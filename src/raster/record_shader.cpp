// Renderer::recordShader: the records pass over the renderer's uploaded scene, as the tracer
// asks for it (base/hit_records.h).
#include "raster/pass_records.h"
#include "raster/renderer.h"

namespace shadelab {

namespace {

class RendererRecordShader : public RecordShader {
 public:
  RendererRecordShader(SceneGpu& gpu, RecordPass pass) : gpu_(gpu), pass_(std::move(pass)) {}
  bool shades(int material) const override { return pass_.shades(material); }
  Result<void> shade(const Scene& scene, const RecordBatch& batch,
                     std::vector<glm::vec4>& out) override {
    return pass_.shade(gpu_, scene, batch, out);
  }
  Result<void> shadeLight(const Scene& scene, const RecordBatch& batch, int light,
                          std::vector<glm::vec4>& out) override {
    return pass_.shade(gpu_, scene, batch, out, light);
  }
  std::vector<std::string> notes() const override { return pass_.notes(); }

 private:
  SceneGpu& gpu_;
  RecordPass pass_;
};

}  // namespace

Result<std::unique_ptr<RecordShader>> Renderer::recordShader(const Scene& scene, bool builtins) {
  auto pass = RecordPass::create(gpu_, scene, desc_.shaderDir, builtins);
  if (!pass) return pass.error();
  return std::unique_ptr<RecordShader>(
      std::make_unique<RendererRecordShader>(gpu_, std::move(*pass)));
}

}  // namespace shadelab
