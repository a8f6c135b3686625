// Scene: plain data that both renderers read — nodes, meshes, materials (scene/material.h),
// textures, lights, camera, environment.
#pragma once

#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/camera.h"
#include "scene/environment.h"
#include "scene/keyboard.h"
#include "scene/material.h"
#include "scene/mesh.h"
#include "scene/node.h"
#include "scene/volume.h"

namespace shadelab {

// How the rasterizer draws planar mirrors (slides 38-42); the tracer needs no such choice.
enum class MirrorMethod {
  Stencil,  // mark the mirror's pixels, draw the reflected scene there, blend the surface on top
  Texture,  // draw the reflected scene into a texture, which the mirror's surface looks up
};

// What the lit shaders show instead of shading (debug views; the surface entry point's,
// shaders/common/entry.glsl).
enum class DebugView {
  Shaded = SHADELAB_DEBUG_SHADED,
  Normals = SHADELAB_DEBUG_NORMALS,
  Tangents = SHADELAB_DEBUG_TANGENTS,
  Handedness = SHADELAB_DEBUG_HANDEDNESS,
  UVs = SHADELAB_DEBUG_UVS,
};
inline constexpr const char* kDebugViewNames[] = {"shaded", "normals", "tangents", "handedness",
                                                  "uvs"};
// By name; an unknown name is Shaded.
inline DebugView parseDebugView(std::string_view name) {
  for (int i = 0; i < int(std::size(kDebugViewNames)); ++i)
    if (name == kDebugViewNames[i]) return DebugView(i);
  return DebugView::Shaded;
}
inline const char* debugViewName(DebugView view) {
  return kDebugViewNames[int(view)];
}

// How many past poses a fur node keeps: the lecture's ring of matrices (slide 59).
inline constexpr int kFurHistory = SHADELAB_FUR_HISTORY;

// What the rasterizer shows instead of the shaded picture (docs/shading.md, "Shadows"): one
// light's shadow map (depth, near dark; a point light's six faces in a 3 x 2 grid), the
// picture with that light's map frusta drawn over it, or its lit mask (white where it reaches,
// black in its shadow, blue where a surface faces away from it).
enum class ShadowDebug { Off, Map, Frustum, Mask };
inline constexpr const char* kShadowDebugNames[] = {"off", "map", "frustum", "mask"};

// The rasterizer's shadow maps (docs/shading.md, "Shadows").
struct ShadowSettings {
  int mapSize = 1024;         // texels a side of each map (a point light has six)
  float bias = 1.0f;          // texels: the looked-up point moves toward the light
  float normalOffset = 1.0f;  // texels: ... and along the surface normal
  int pcf = 3;                // filter kernel side: pcf x pcf taps, each a 2x2 comparison
  int areaSamples = 16;       // the tracer's shadow rays per area light (radius > 0) per hit
  ShadowDebug debug = ShadowDebug::Off;  // the rasterizer's debug views of the shadow maps
  int debugLight = 0;                    // ... of this light (among those that are on)
  bool operator==(const ShadowSettings&) const = default;
};

// What the rasterizer's shaders write. Linear: linear light, which the renderer sRGB-encodes for
// the display (every built-in technique). Display: the values the display shows, encoded by the
// shaders themselves (a custom shader's pow(c, 1 / 2.2)), stored as they are in an RGBA8 target.
enum class Output { Linear, Display };

// What a frame gives the shaders besides the scene, as the dialects name it
// (docs/foreign-shaders.md): Shadertoy's iTimeDelta, iFrame, iMouse (pixels, from the bottom left:
// xy where the button is held, zw where it went down, z negative while up, w negative after the
// click frame), iDate (year, month from 0, day, seconds into the day) and the keyboard.
struct FrameInputs {
  float timeDelta = 0.0f;
  int frame = 0;
  glm::vec4 mouse{0.0f};
  glm::vec4 date{0.0f};
  KeyRows keys;  // the keyboard (scene/keyboard.h): none held where nothing feeds it
  bool operator==(const FrameInputs&) const = default;
};

// A screen pass (docs/foreign-shaders.md, "Screen shaders and passes"): a fragment shader over
// the whole picture — Shadertoy's (mainImage) or a plain one — reading up to four channels, its
// output kept in a floating-point buffer. The last pass is the picture, display-referred.
// How a channel is sampled, as Shadertoy's sampler settings: `filter` and `wrap` (a pass's
// buffer with Mipmap gets its mipmaps made each time it is drawn), `vflip` (a texture's row 0 at
// the top: upright; buffers are read as drawn) and `srgb` (a texture decoded to linear as it is
// sampled; -1: as the texture key says).
struct ChannelSampler {
  enum class Filter { Nearest, Linear, Mipmap };
  enum class Wrap { Clamp, Repeat };
  Filter filter = Filter::Linear;
  Wrap wrap = Wrap::Clamp;
  bool vflip = true;
  int srgb = -1;
  bool operator==(const ChannelSampler&) const = default;
};
struct PassChannel {
  // SceneDepth: its depth buffer, in r; Environment: the sky's cube map. That and a cube-map
  // pass are samplerCube channels (the pass is compiled with SHADELAB_CHANNELn_CUBE defined).
  // Keyboard: the keys (scene/keyboard.h), Shadertoy's 256x3 texture; Volume: a 3D texture
  // (Scene::volumes, a sampler3D channel: SHADELAB_CHANNELn_3D).
  enum class Kind { Pass, Texture, Scene, SceneDepth, Environment, Keyboard, Volume };
  Kind kind = Kind::Scene;
  int index =
      -1;  // Pass: which (itself or a later one: its previous frame); Texture, Volume: which
  // Set: the channel is sampled so (a sampler object); unset: as the texture is made (a
  // texture's mipmaps and anisotropy, a buffer's linear filter, clamped).
  std::optional<ChannelSampler> sampler;
  bool operator==(const PassChannel&) const = default;
};
// Shadertoy's defaults: a texture mipmapped and repeated, anything else linear and clamped.
inline ChannelSampler defaultSampler(PassChannel::Kind kind) {
  if (kind != PassChannel::Kind::Texture) return {};
  return {.filter = ChannelSampler::Filter::Mipmap, .wrap = ChannelSampler::Wrap::Repeat};
}
struct ScreenPass {
  std::string name;
  std::string fragment;                     // a file path
  std::vector<PassChannel> channels;        // iChannel0 ... iChannel3
  std::vector<std::string> defines;         // "NAME" or "NAME VALUE" (glslViewer's BUFFER_0 ...)
  std::map<std::string, std::string> bind;  // uniform -> system value, as a material's
  std::map<std::string, UniformValue> uniforms;  // its annotated uniforms' Params
  // A cube-map pass (Shadertoy's Cube A): drawn once per face into six square faces of this
  // size, read by a channel as a samplerCube; 0: a picture-sized pass.
  int cube = 0;
  bool operator==(const ScreenPass&) const = default;
};

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Texture> textures;
  std::vector<Volume> volumes;  // the screen passes' 3D textures
  std::vector<Material> materials;
  Node root{.name = "root"};
  std::vector<Light> lights;
  float exposure = 1.0f;  // multiplies every light's colors (exposedLights)
  float time = 0.0f;      // seconds: when the scene was posed (shaders read it)
  FrameInputs inputs;     // the frame's other inputs (custom shaders read them)
  Camera camera;
  glm::vec3 ambient{0.0f};     // Phong's ambient light (times the diffuse color)
  Environment environment;     // the sky; empty: the background color, and black reflections
  glm::vec3 background{0.0f};  // linear clear color when there is no environment
  MirrorMethod mirrorMethod = MirrorMethod::Stencil;
  Output output = Output::Linear;  // Display: custom shaders only, no sky (the scene file checks)
  bool shadows = false;  // shadows: the tracer's shadow rays, the rasterizer's shadow maps
  ShadowSettings shadowSettings;
  std::vector<ScreenPass> passes;  // after the 3D picture (its "scene" channel), in order
  DebugView debugView = DebugView::Shaded;
  // Fur lag: pastWorlds[node][k] is the node's world transform k steps ago (k = 0: now), at most
  // kFurHistory of them. Filled by whoever animates the scene: buildScene from animate at
  // t - k * lagStep; a viewer from its frames. Missing entries mean no lag.
  float lagStep = 0.0f;  // seconds per step; 0: no lag
  std::map<std::string, std::vector<glm::mat4>> pastWorlds;

  int addMesh(Mesh mesh) { return push(meshes, std::move(mesh)); }
  int addTexture(Texture texture) { return push(textures, std::move(texture)); }
  int addMaterial(Material material) { return push(materials, std::move(material)); }
  bool operator==(const Scene&) const = default;

 private:
  template <class T>
  static int push(std::vector<T>& v, T item) {
    v.push_back(std::move(item));
    return int(v.size()) - 1;
  }
};

}  // namespace shadelab
