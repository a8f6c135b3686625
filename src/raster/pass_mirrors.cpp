// Planar mirrors (slides 38-42): the mirror is a hole through which a mirrored copy of the scene
// shows. Two methods: the stencil buffer, or a texture the mirror's surface looks up.
#include "raster/pass_mirrors.h"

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
void MirrorPass::drawReflection(const RasterFrame& frame, const RenderView& direct, int mirror,
                                const DrawWorld& drawWorld) {
  const Plane& plane = frame.drawables[size_t(mirror)].plane;
  RenderView view = direct;
  view.mirror = reflectionMatrix(plane);
  view.clipPlane = -plane.asVec4();  // keeps the mirrored world behind the mirror
  view.skipNode = mirror;
  frame.setView(view);
  if (hasClipDistances()) glEnable(kGlClipDistance0);
  drawWorld(view);  // the sky needs no clipping, and has no winding
  glFrontFace(GL_CCW);
  if (hasClipDistances()) glDisable(kGlClipDistance0);
}

Result<void> MirrorPass::ensureTarget(const RendererDesc& desc) {
  if (reflection_.id()) return {};
  if (desc.msaa > 1) {
    auto msaa =
        Framebuffer::create({.width = desc.width, .height = desc.height, .samples = desc.msaa});
    if (!msaa) return msaa.error();
    reflectionMsaa_ = std::move(*msaa);
  }
  auto target =
      Framebuffer::create({.width = desc.width,
                           .height = desc.height,
                           .depth = desc.msaa == 1 ? FramebufferDesc::Depth::Depth24Stencil8
                                                   : FramebufferDesc::Depth::None});
  if (!target) return target.error();
  reflection_ = std::move(*target);
  return {};
}

void MirrorPass::draw(const RasterFrame& frame, const RenderView& direct, const Framebuffer& target,
                      const DrawWorld& drawWorld) {
  const std::vector<Drawable>& drawables = frame.drawables;
  std::vector<int> mirrors;
  for (size_t i = 0; i < drawables.size(); ++i)
    if (drawables[i].pass == RasterPass::Mirror) mirrors.push_back(int(i));
  if (mirrors.empty()) return;

  if (frame.scene.mirrorMethod == MirrorMethod::Texture && reflection_.id())
    drawTextures(frame, direct, target, mirrors, drawWorld);
  else
    drawStencil(frame, direct, mirrors, drawWorld);
}

void MirrorPass::drawStencil(const RasterFrame& frame, const RenderView& direct,
                             const std::vector<int>& mirrors, const DrawWorld& drawWorld) {
  const std::vector<Drawable>& drawables = frame.drawables;
  // 1. Mark each mirror's visible pixels with its number (the nearer mirror wins).
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  frame.setView(direct);
  for (size_t n = 0; n < mirrors.size(); ++n) {
    glStencilFunc(GL_ALWAYS, GLint(n + 1), 0xFF);
    frame.gpu.draw(drawables[size_t(mirrors[n])], direct, SHADELAB_MIRROR_SURFACE, frame.stats);
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);

  // 2. Inside each mark, the mirrored scene and the mirrored sky.
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  for (size_t n = 0; n < mirrors.size(); ++n) {
    if (!facesCamera(drawables[size_t(mirrors[n])].plane, direct.eye)) continue;
    glStencilFunc(GL_EQUAL, GLint(n + 1), 0xFF);
    drawReflection(frame, direct, mirrors[n], drawWorld);
  }
  glDisable(GL_STENCIL_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);

  // 3. The mirrors' surfaces on top: out = surface (1 - F) + reflection F (alpha = 1 - F, the
  // surface premultiplied by the shader).
  frame.setView(direct);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  for (int m : mirrors)
    frame.gpu.draw(drawables[size_t(m)], direct,
                   facesCamera(drawables[size_t(m)].plane, direct.eye) ? SHADELAB_MIRROR_BLENDED
                                                                       : SHADELAB_MIRROR_SURFACE,
                   frame.stats);
  glDisable(GL_BLEND);
}

// Render to texture: each mirror's reflection into reflection_, then its surface, which samples
// it at its own pixel (gl_FragCoord / viewportSize).
void MirrorPass::drawTextures(const RasterFrame& frame, const RenderView& direct,
                              const Framebuffer& target, const std::vector<int>& mirrors,
                              const DrawWorld& drawWorld) {
  const std::vector<Drawable>& drawables = frame.drawables;
  bool msaa = frame.desc.msaa > 1;
  for (int m : mirrors) {
    bool front = facesCamera(drawables[size_t(m)].plane, direct.eye);
    if (front) {
      (msaa ? reflectionMsaa_ : reflection_).bind();
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      drawReflection(frame, direct, m, drawWorld);
      if (msaa) reflectionMsaa_.resolveTo(reflection_);
      target.bind();
      reflection_.colorTexture().bind(SHADELAB_UNIT_REFLECTION);
    }
    frame.setView(direct);
    frame.gpu.draw(drawables[size_t(m)], direct,
                   front ? SHADELAB_MIRROR_TEXTURE : SHADELAB_MIRROR_SURFACE, frame.stats);
  }
  frame.gpu.white().bind(SHADELAB_UNIT_REFLECTION);
}

}  // namespace shadelab
