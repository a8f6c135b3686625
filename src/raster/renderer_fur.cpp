// Shell fur (slides 54-60): each furry node's shells, the lagging ring of past poses, blending.
#include <algorithm>
#include <array>
#include <span>

#include "raster/renderer.h"

namespace shadelab {

// Shell fur (slides 54-60), after the sky so the strands blend over it: each fur node's shells,
// inner to outer, blended, shell i drawn with the node's pose i / lagShells steps ago.
// `layers`: the skin alone, the shells alone (drawn after an MSAA resolve), or both.
void Renderer::passFur(const Scene& scene, const RenderView& view,
                       const std::vector<Drawable>& drawables, FurLayers layers) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (size_t i = 0; i < drawables.size(); ++i) {
    const Drawable& d = drawables[i];
    if (d.pass != RasterPass::Fur || int(i) == view.skipNode) continue;
    const Fur& fur = d.material->fur;
    Program& program = programFor(*d.material);
    program.bind();
    // The lecture's ring of previous matrices; steps it does not hold repeat the oldest it has.
    std::array<glm::mat4, kFurHistory> past;
    auto it = scene.pastWorlds.find(d.node->name);
    for (size_t k = 0; k < past.size(); ++k) {
      bool known = it != scene.pastWorlds.end() && !it->second.empty();
      glm::mat4 world = !known ? d.world : it->second[std::min(k, it->second.size() - 1)];
      past[k] = view.mirror * world;
    }
    program.set("pastToWorld", std::span<const glm::mat4>(past));
    setFrontFace(past[0]);
    bindMaterial(d);  // shell spacing, count, lag, gravity, strands: the material block
    if (ownShaders(*d.material)) applyCustomFeeds(program, d, view);
    const GpuMesh& mesh = meshes_[size_t(d.node->mesh)];
    auto drawShells = [&](int first, int n) {
      if (n <= 0) return;
      if (desc_.furInstancing) {
        program.set("shellBase", first);
        mesh.drawInstanced(n);
        count(mesh, n);
        return;
      }
      for (int shell = first; shell < first + n; ++shell) {
        program.set("shellBase", shell);
        mesh.draw();
        count(mesh);
      }
    };
    if (layers == FurLayers::All && !desc_.furCullBackShells) {
      drawShells(0, fur.shells);
      continue;
    }
    if (layers != FurLayers::Shells) drawShells(0, 1);  // the skin, both sides (teapots are open)
    if (layers == FurLayers::Skin) continue;
    if (desc_.furCullBackShells) glEnable(GL_CULL_FACE);
    drawShells(1, fur.shells - 1);
    glDisable(GL_CULL_FACE);
  }
  glDisable(GL_BLEND);
}

}  // namespace shadelab
