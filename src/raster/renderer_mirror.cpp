// Planar mirrors (slides 38-42): the mirror is a hole through which a mirrored copy of the scene
// shows. Two methods: the stencil buffer, or a texture the mirror's surface looks up.
#include "raster/renderer.h"

namespace shadelab {

namespace {

// A mirror reflects only when seen from its front.
bool facesCamera(const Plane& plane, glm::vec3 eye) {
  return plane.signedDistance(eye) > 0.0f;
}

}  // namespace

// The scene mirrored about mirror `mirror`'s plane: the mirrored world with the real camera,
// mirrored lights (each draw's winding flips with its mirrored matrix: setFrontFace) and a clip
// plane through the mirror, so nothing in front of it (which mirrors to behind it) shows.
void Renderer::drawReflection(const Scene& scene, const RenderView& direct,
                              const std::vector<Drawable>& drawables, int mirror) {
  const Plane& plane = drawables[size_t(mirror)].plane;
  RenderView view = direct;
  view.mirror = reflectionMatrix(plane);
  view.clipPlane = -plane.asVec4();  // keeps the mirrored world behind the mirror
  view.skipNode = mirror;
  setView(scene, view);
  if (hasClipDistances()) glEnable(kGlClipDistance0);
  drawWorld(scene, view, drawables);  // the sky needs no clipping, and has no winding
  glFrontFace(GL_CCW);
  if (hasClipDistances()) glDisable(kGlClipDistance0);
}

void Renderer::passMirrors(const Scene& scene, const RenderView& direct,
                           const std::vector<Drawable>& drawables) {
  std::vector<int> mirrors;
  for (size_t i = 0; i < drawables.size(); ++i)
    if (drawables[i].pass == RasterPass::Mirror) mirrors.push_back(int(i));
  if (mirrors.empty()) return;

  if (scene.mirrorMethod == MirrorMethod::Texture && reflection_.id()) {
    passMirrorTextures(scene, direct, drawables, mirrors);
    return;
  }

  // 1. Mark each mirror's visible pixels with its number (the nearer mirror wins).
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  setView(scene, direct);
  for (size_t n = 0; n < mirrors.size(); ++n) {
    glStencilFunc(GL_ALWAYS, GLint(n + 1), 0xFF);
    draw(drawables[size_t(mirrors[n])], direct, SHADELAB_MIRROR_SURFACE);
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);

  // 2. Inside each mark, the mirrored scene and the mirrored sky.
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  for (size_t n = 0; n < mirrors.size(); ++n) {
    if (!facesCamera(drawables[size_t(mirrors[n])].plane, direct.eye)) continue;
    glStencilFunc(GL_EQUAL, GLint(n + 1), 0xFF);
    drawReflection(scene, direct, drawables, mirrors[n]);
  }
  glDisable(GL_STENCIL_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);

  // 3. The mirrors' surfaces on top: out = surface (1 - F) + reflection F (alpha = 1 - F, the
  // surface premultiplied by the shader).
  setView(scene, direct);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  for (int m : mirrors)
    draw(drawables[size_t(m)], direct,
         facesCamera(drawables[size_t(m)].plane, direct.eye) ? SHADELAB_MIRROR_BLENDED
                                                             : SHADELAB_MIRROR_SURFACE);
  glDisable(GL_BLEND);
}

// Render to texture: each mirror's reflection into reflection_, then its surface, which samples
// it at its own pixel (gl_FragCoord / viewportSize).
void Renderer::passMirrorTextures(const Scene& scene, const RenderView& direct,
                                  const std::vector<Drawable>& drawables,
                                  const std::vector<int>& mirrors) {
  for (int m : mirrors) {
    bool front = facesCamera(drawables[size_t(m)].plane, direct.eye);
    if (front) {
      const Framebuffer& target = desc_.msaa > 1 ? reflectionMsaa_ : reflection_;
      target.bind();
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      drawReflection(scene, direct, drawables, m);
      if (desc_.msaa > 1) reflectionMsaa_.resolveTo(reflection_);
      sceneTarget_.bind();
      reflection_.colorTexture().bind(kUnitReflection);
    }
    setView(scene, direct);
    draw(drawables[size_t(m)], direct, front ? SHADELAB_MIRROR_TEXTURE : SHADELAB_MIRROR_SURFACE);
  }
  white_.bind(kUnitReflection);
}

}  // namespace shadelab
