// A lower-bound program's state (internal to bench/: lower_bound.cpp draws with it,
// lower_bound_setup.cpp makes it).
#pragma once

#include <map>
#include <utility>
#include <vector>

#include <epoxy/gl.h>

#include "bench/lower_bound.h"
#include "bench/lower_bound_shaders.h"
#include "scene/plane.h"

namespace shadelab {

struct LowerBound::State {
  struct Program {
    GLuint id = 0;
    GLint clip, world, normalWorld, eye, ambient, lightPos, lightColor, lightSpecular, clipPlane,
        mirrorNormal, pastToWorld, shellBase;
  };
  struct Draw {
    GLuint vao = 0, buffers[5] = {};
    GLsizei count = 0;
    const Node* node;
    const Material* material;
    size_t program, reflected;  // programs[]: in the direct view, in the mirror
    bool fur = false;           // drawn after the sky, blended, its shells instanced
    int shells = 1;
    bool mirror = false;  // the mirror itself: `program` over its reflection, `reflected`
                          // alone
    Plane plane;          // the mirror's, in its model space
  };
  const Scene* scene = nullptr;
  glm::ivec2 size;
  int msaa = 1;
  std::vector<Program> programs;
  std::map<std::pair<const Material*, lower_bound::Variant>, size_t> programOf;
  const Material* mirrorMaterial = nullptr;
  GLuint skyReflected = 0;
  GLint skyReflectedFromClip = -1, skyMirrorNormal = -1;
  std::vector<Draw> draws;
  std::vector<GLuint> textures;
  GLuint white = 0, sky = 0, skyProgram = 0, emptyVao = 0;
  GLint skyFromClip = -1;
  GLuint fbo[2] = {}, rb[3] = {}, resolved = 0;  // rb[2]: the resolve's depth, with fur
  bool furLate = false;      // msaa > 1 and fur: its shells drawn after the resolve
  bool floatTarget = false;  // a mirror: RGBA16F, encoded into sRGB8 by the resolving blit
  int lights = 0;
  bool sceneW = false;  // Scene W: RGBA8, gamma in the shader, back faces culled

  float skySize = 1.0f;  // the sky's cube face, texels

  Result<void> setUp();
  Result<void> setUpSky();
  size_t programFor(const Material* m, lower_bound::Variant variant, std::string& failure);
  void addDraw(const Node& n, std::string& failure);
  Result<void> createTargets();

  // One frame: the camera, the lights and the nodes' transforms as the scene is now.
  struct FrameView {
    glm::mat4 projection{1.0f}, view{1.0f}, viewProj{1.0f};
    std::vector<Light> exposed;
    std::vector<glm::mat4> worlds;  // by draw
    const Draw* mirror = nullptr;
    Plane plane;  // the mirror's, world space
  };
  FrameView beginFrame();
  void setLights(const Program& p, const FrameView& f, const glm::mat4& reflect);
  void drawNodes(const FrameView& f, const glm::mat4& reflect, bool reflected, bool mirrors);
  void drawSky(const FrameView& f, GLuint program, GLint fromClip, const glm::mat4& reflect);
  void drawMirror(const FrameView& f);
  void drawFur(const FrameView& f, bool skin, bool shells);
  void frame();
  ~State();
};

}  // namespace shadelab
