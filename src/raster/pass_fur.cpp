// Shell fur (slides 54-60): each furry node's shells, the lagging ring of past poses, blending.
#include <algorithm>
#include <array>
#include <span>

#include "raster/pass_fur.h"

namespace shadelab {

// Shell fur (slides 54-60), after the sky so the strands blend over it: each fur node's shells,
// inner to outer, blended, shell i drawn with the node's pose i / lagShells steps ago.
// `layers`: the skin alone, the shells alone (drawn after an MSAA resolve), or both.
void FurPass::draw(const RasterFrame& frame, const RenderView& view, Layers layers) const {
  const std::vector<Drawable>& drawables = frame.drawables;
  const Scene& scene = frame.scene;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (size_t i = 0; i < drawables.size(); ++i) {
    const Drawable& d = drawables[i];
    if (d.pass != RasterPass::Fur || int(i) == view.skipNode) continue;
    const Fur& fur = d.material->fur;
    Program& program = frame.gpu.programFor(*d.material);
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
    SceneGpu::setFrontFace(past[0]);
    frame.gpu.bindMaterial(d);  // shell spacing, count, lag, gravity, strands: the material block
    if (ownShaders(*d.material)) frame.gpu.applyCustomFeeds(program, d, view);
    const GpuMesh& mesh = frame.gpu.mesh(d);
    auto drawShells = [&](int first, int n) {
      if (n <= 0) return;
      if (instancing_) {
        program.set("shellBase", first);
        mesh.drawInstanced(n);
        frame.stats.count(mesh, n);
        return;
      }
      for (int shell = first; shell < first + n; ++shell) {
        program.set("shellBase", shell);
        mesh.draw();
        frame.stats.count(mesh);
      }
    };
    if (layers == Layers::All && !cullBackShells_) {
      drawShells(0, fur.shells);
      continue;
    }
    if (layers != Layers::Shells) drawShells(0, 1);  // the skin, both sides (teapots are open)
    if (layers == Layers::Skin) continue;
    if (cullBackShells_) glEnable(GL_CULL_FACE);
    drawShells(1, fur.shells - 1);
    glDisable(GL_CULL_FACE);
  }
  glDisable(GL_BLEND);
}

}  // namespace shadelab
