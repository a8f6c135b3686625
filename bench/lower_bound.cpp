// The lower-bound programs (bench/lower_bound.h): what the cheapest hand-written GL 3.3 program
// does to draw the scene's picture. Choices, each measured on llvmpipe (docs/architecture.md,
// "The lower bound", has the figures):
// - one sRGB8 target that GL encodes on write (GL_FRAMEBUFFER_SRGB): no float target, no
//   full-screen pass; with MSAA a multisampled one resolved by a blit;
// - a shader per material, generated with the material's constants and the number of lights
//   written in as literals (bench/lower_bound_shaders.cpp), plain uniforms for what moves;
// - 24-bit depth without stencil; the sky a single triangle at the far plane after the opaques;
// - the scene's own textures as it asks for them (sRGB, mipmaps, anisotropy);
// - fur's shells (not its skin), with MSAA, after the resolve into the one-sample target with
//   the resolved depth, as the framework draws them (RendererDesc::furShellsAfterResolve);
// - a mirror: its pixels marked in the stencil, the mirrored world drawn there times the
//   mirror's reflectance F (written into each reflected shader), then the mirror's surface times
//   1 - F added, in an RGBA16F target that the blit resolving it encodes into sRGB8 (an sRGB8
//   target rounds a tenth of the values one step from the framework's picture).
#include "bench/lower_bound.h"
#include "bench/gl_texture.h"
#include "bench/lower_bound_state.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <type_traits>
#include <variant>
#include <vector>

#include <epoxy/gl.h>
#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "base/color.h"
#include "scene/material.h"
#include "scene/plane.h"

namespace shadelab {

namespace {

using namespace lower_bound;

const Material kNoMaterial{};

}  // namespace

std::string lowerBoundUnsupported(const Scene& scene) {
  if (scene.shadows) return "it has shadows";
  if (scene.debugView != DebugView::Shaded) return "it shows a debug view";
  for (const Light& l : scene.lights)
    if (l.enabled && l.type != LightType::Point) return "a light is not a point light";
  std::string why;
  bool sceneW = false, plain = false;
  int mirrors = 0, furs = 0;
  traverse(scene.root, [&](const Node& n, const glm::mat4&) {
    if (n.mesh < 0 || !why.empty()) return;
    const Material& m = n.material >= 0 ? scene.materials[size_t(n.material)] : kNoMaterial;
    Technique t = m.technique;
    if (isSceneW(m)) {
      sceneW = true;
      return;
    }
    plain = true;
    mirrors += t == Technique::PlanarMirror;
    furs += t == Technique::Fur;
    if (t != Technique::Diffuse && t != Technique::Phong && t != Technique::BlinnPhong &&
        t != Technique::NormalMap && t != Technique::EnvironmentMap &&
        t != Technique::PlanarMirror && t != Technique::Fur)
      why = fmt::format("a material uses the '{}' technique", techniqueName(t));
    else if (m.emissive != glm::vec3(0.0f) || m.emissiveMap >= 0)
      why = "a material emits light";
    else if (!scene.meshes[size_t(n.mesh)].colors.empty())
      why = "a mesh has vertex colors";
    else if (t == Technique::EnvironmentMap && scene.environment.empty())
      why = "an environment-mapped material has no sky";
  });
  if (why.empty() && sceneW && plain) return "Scene W's shader beside other materials";
  if (why.empty() && mirrors > 1) return "it has more than one mirror";
  if (why.empty() && mirrors > 0 && furs > 0) return "it has fur and a mirror";
  if (why.empty() && mirrors == 1 && scene.mirrorMethod != MirrorMethod::Stencil)
    return "its mirror is drawn by the texture method";
  return why;
}

// The frame's camera, lights and node transforms, and the mirror's world plane.
LowerBound::State::FrameView LowerBound::State::beginFrame() {
  FrameView f;
  const Camera& camera = scene->camera;
  f.projection = camera.projection(float(size.x) / float(size.y));
  f.view = camera.view();
  f.viewProj = f.projection * f.view;
  f.exposed = exposedLights(scene->lights, scene->exposure);
  f.worlds.resize(draws.size());
  std::map<const Node*, glm::mat4> at;
  traverse(scene->root, [&](const Node& n, const glm::mat4& world) { at[&n] = world; });
  for (size_t i = 0; i < draws.size(); ++i) {
    f.worlds[i] = at[draws[i].node];
    if (draws[i].mirror) {
      f.mirror = &draws[i];
      f.plane = transformPlane(draws[i].plane, f.worlds[i]);
    }
  }
  return f;
}

// The eye, the ambient light and the lights (moved by `reflect`) into program p.
void LowerBound::State::setLights(const Program& p, const FrameView& f, const glm::mat4& reflect) {
  std::vector<glm::vec3> pos, color, specular;
  for (const Light& l : f.exposed) {
    pos.push_back(glm::vec3(reflect * glm::vec4(l.position, 1.0f)));
    color.push_back(l.color);
    specular.push_back(l.specular);
  }
  if (pos.empty()) pos = color = specular = {glm::vec3(0.0f)};
  glUniform3fv(p.eye, 1, glm::value_ptr(scene->camera.eye));
  glUniform3fv(p.ambient, 1, glm::value_ptr(scene->ambient));
  glUniform3fv(p.lightPos, GLsizei(pos.size()), glm::value_ptr(pos[0]));
  glUniform3fv(p.lightColor, GLsizei(pos.size()), glm::value_ptr(color[0]));
  glUniform3fv(p.lightSpecular, GLsizei(pos.size()), glm::value_ptr(specular[0]));
}

// Draws the mirror (`mirrors`) or the other surfaces but fur with world transform
// `reflect` * world (identity: direct).
void LowerBound::State::drawNodes(const FrameView& f, const glm::mat4& reflect, bool reflected,
                                  bool mirrors) {
  size_t bound = programs.size();
  for (size_t i = 0; i < draws.size(); ++i) {
    const Draw& d = draws[i];
    if (mirrors ? !d.mirror : (d.mirror || d.fur)) continue;
    size_t index = reflected ? d.reflected : d.program;
    const Program& p = programs[index];
    if (bound != index) {
      bound = index;
      glUseProgram(p.id);
      setLights(p, f, reflect);
      if (f.mirror) {
        glm::vec4 clipPlane = -f.plane.asVec4();  // keeps the mirrored world behind the mirror
        glUniform4fv(p.clipPlane, 1, glm::value_ptr(clipPlane));
        glUniform3fv(p.mirrorNormal, 1, glm::value_ptr(f.plane.normal));
      }
    }
    glm::mat4 world = reflect * f.worlds[i];
    glFrontFace(glm::determinant(glm::mat3(world)) < 0.0f ? GL_CW : GL_CCW);
    glm::mat4 clip = f.viewProj * world;
    glm::mat3 normalWorld = glm::transpose(glm::inverse(glm::mat3(world)));
    glUniformMatrix4fv(p.clip, 1, GL_FALSE, glm::value_ptr(clip));
    glUniformMatrix4fv(p.world, 1, GL_FALSE, glm::value_ptr(world));
    glUniformMatrix3fv(p.normalWorld, 1, GL_FALSE, glm::value_ptr(normalWorld));
    const Material& m = *d.material;
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, m.normalMap >= 0 ? textures[size_t(m.normalMap)] : white);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m.texture >= 0 ? textures[size_t(m.texture)] : white);
    glBindVertexArray(d.vao);
    glDrawElements(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr);
  }
  glFrontFace(GL_CCW);
}

void LowerBound::State::drawSky(const FrameView& f, GLuint program, GLint fromClip,
                                const glm::mat4& reflect) {
  glm::mat4 rotation = glm::mat4(glm::mat3(f.view * reflect));
  glm::mat4 skyFromClipMatrix = glm::inverse(f.projection * rotation);
  glUseProgram(program);
  glUniformMatrix4fv(fromClip, 1, GL_FALSE, glm::value_ptr(skyFromClipMatrix));
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glBindVertexArray(emptyVao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

// The mirror's pixels marked, the mirrored world drawn in them times the mirror's F, then the
// mirror's surface times 1 - F added over it.
void LowerBound::State::drawMirror(const FrameView& f) {
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  drawNodes(f, glm::mat4(1.0f), false, true);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glm::mat4 reflect = reflectionMatrix(f.plane);
  glEnable(GL_CLIP_DISTANCE0);
  drawNodes(f, reflect, true, false);
  glDisable(GL_CLIP_DISTANCE0);
  if (sky) {
    glUseProgram(skyReflected);
    glUniform3fv(skyMirrorNormal, 1, glm::value_ptr(f.plane.normal));
    drawSky(f, skyReflected, skyReflectedFromClip, reflect);
  }
  glDisable(GL_STENCIL_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  drawNodes(f, glm::mat4(1.0f), false, true);
  glDisable(GL_BLEND);
}

// Fur, over the sky: the skin both sides, then the shells facing the eye, blended.
void LowerBound::State::drawFur(const FrameView& f, bool skin, bool shells) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (size_t i = 0; i < draws.size(); ++i) {
    const Draw& d = draws[i];
    if (!d.fur) continue;
    const Program& p = programs[d.program];
    glUseProgram(p.id);
    setLights(p, f, glm::mat4(1.0f));
    glUniformMatrix4fv(p.clip, 1, GL_FALSE, glm::value_ptr(f.viewProj));
    std::array<glm::mat4, kFurHistory> past;
    auto it = scene->pastWorlds.find(d.node->name);
    bool known = it != scene->pastWorlds.end() && !it->second.empty();
    for (size_t k = 0; k < past.size(); ++k)
      past[k] = known ? it->second[std::min(k, it->second.size() - 1)] : f.worlds[i];
    glUniformMatrix4fv(p.pastToWorld, kFurHistory, GL_FALSE, glm::value_ptr(past[0]));
    glFrontFace(glm::determinant(glm::mat3(past[0])) < 0.0f ? GL_CW : GL_CCW);
    const Material& m = *d.material;
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, m.fur.strands >= 0 ? textures[size_t(m.fur.strands)] : white);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m.texture >= 0 ? textures[size_t(m.texture)] : white);
    glBindVertexArray(d.vao);
    if (skin) {
      glUniform1i(p.shellBase, 0);
      glDrawElementsInstanced(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr, 1);
    }
    if (shells && d.shells > 1) {
      glEnable(GL_CULL_FACE);
      glUniform1i(p.shellBase, 1);
      glDrawElementsInstanced(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr, d.shells - 1);
      if (!sceneW) glDisable(GL_CULL_FACE);
    }
    glFrontFace(GL_CCW);
  }
  glDisable(GL_BLEND);
}

void LowerBound::State::frame() {
  FrameView f = beginFrame();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  glViewport(0, 0, size.x, size.y);
  if (sceneW) {  // its page: a closed teapot, back faces culled, gamma in the shader
    glEnable(GL_CULL_FACE);
  } else {
    glEnable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_CULL_FACE);  // the teapot is open: both sides are drawn and lit
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glm::vec3 clear = scene->background;  // linear; Scene W's RGBA8 target takes it encoded
  if (sceneW) clear = {linearToSrgb(clear.x), linearToSrgb(clear.y), linearToSrgb(clear.z)};
  glClearColor(clear.x, clear.y, clear.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | (mirrorMaterial ? GL_STENCIL_BUFFER_BIT : 0));
  if (sky) {
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_CUBE_MAP, sky);
  }
  if (f.mirror && f.plane.signedDistance(scene->camera.eye) > 0.0f)
    drawMirror(f);
  else if (f.mirror)
    drawNodes(f, glm::mat4(1.0f), true, true);  // seen from behind: its surface alone
  drawNodes(f, glm::mat4(1.0f), false, false);
  if (sky) drawSky(f, skyProgram, skyFromClip, glm::mat4(1.0f));  // where nothing was drawn
  // With MSAA the fur's shells after the resolve, at one sample per pixel.
  drawFur(f, true, !furLate);
  if (msaa > 1 || floatTarget) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
    glBlitFramebuffer(0, 0, size.x, size.y, 0, 0, size.x, size.y,
                      GL_COLOR_BUFFER_BIT | (furLate ? GL_DEPTH_BUFFER_BIT : 0u), GL_NEAREST);
  }
  if (furLate) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
    drawFur(f, false, true);
  }
  glDisable(GL_FRAMEBUFFER_SRGB);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

LowerBound::State::~State() {
  glBindVertexArray(0);
  for (Draw& d : draws) {
    glDeleteVertexArrays(1, &d.vao);
    glDeleteBuffers(5, d.buffers);
  }
  for (const Program& p : programs) glDeleteProgram(p.id);
  glDeleteTextures(GLsizei(textures.size()), textures.data());
  glDeleteTextures(1, &white);
  if (sky) glDeleteTextures(1, &sky);
  if (skyProgram) glDeleteProgram(skyProgram);
  if (skyReflected) glDeleteProgram(skyReflected);
  if (emptyVao) glDeleteVertexArrays(1, &emptyVao);
  glDeleteFramebuffers(2, fbo);
  glDeleteRenderbuffers(3, rb);
  if (resolved) glDeleteTextures(1, &resolved);
}

Result<std::unique_ptr<LowerBound>> LowerBound::create(const Scene& scene, glm::ivec2 size,
                                                       int msaa) {
  if (std::string why = lowerBoundUnsupported(scene); !why.empty())
    return makeError("the floor program cannot draw this scene: {}", why);
  std::unique_ptr<LowerBound> f(new LowerBound);
  f->state_ = std::make_unique<State>();
  f->state_->scene = &scene;
  f->state_->size = size;
  f->state_->msaa = std::max(1, msaa);
  if (auto ok = f->state_->setUp(); !ok) return ok.error();
  return f;
}

LowerBound::~LowerBound() = default;

void LowerBound::frame() {
  state_->frame();
}

Image8 LowerBound::readback() const {
  glm::ivec2 size = state_->size;
  Image8 rgba = Image8::create(size.x, size.y, 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER,
                    state_->fbo[state_->msaa > 1 || state_->floatTarget ? 1 : 0]);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, rgba.pixels.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  flipVertical(rgba);
  return convertChannels(rgba, 3);
}

std::string LowerBound::describe() {
  return "sRGB8 target (GL_FRAMEBUFFER_SRGB, MSAA resolved by a blit; with a mirror RGBA16F "
         "encoded by that blit), 24-bit depth, a shader per material with its constants and "
         "light count as literals, sky last, fur's shells after the resolve, a mirror's "
         "reflection times F in its shaders";
}

}  // namespace shadelab
