// Screen passes (pass_screen.cpp, Scene::passes, docs/foreign-shaders.md) after the 3D picture:
// each a fragment shader over the screen quad into float buffers of its own.
#pragma once

#include <array>
#include <map>
#include <tuple>
#include <vector>

#include "gpu/cube_target.h"
#include "gpu/framebuffer.h"
#include "gpu/texture.h"
#include "raster/frame_targets.h"
#include "raster/scene_gpu.h"

namespace shadelab {

// Whether a pass's channel is read as a samplerCube: the sky, or a cube-map pass.
bool readsCube(const Scene& scene, const PassChannel& channel);
// A screen pass's program (screen.vert and its fragment shader, with glslViewer's platform
// define, SHADELAB_CHANNELn_CUBE for each cube channel, SHADELAB_CUBE_PASS for a cube-map pass)
// and the material its feeds are resolved for.
ProgramFiles screenPassFiles(const Scene& scene, const ScreenPass& pass);
Material screenPassMaterial(const ScreenPass& pass);

class ScreenPasses {
 public:
  static ScreenPasses create();
  // upload(): the passes' feeds (into `gpu`: their errors fail upload(), their warnings are the
  // scene's), their buffers cleared (feedback starts from zero), their channels' textures.
  Result<void> prepare(const Scene& scene, SceneGpu& gpu, const FrameTargets& targets);
  // Whether a pass reads the scene's depth (passesOver() then draws the 3D part for it).
  bool readsDepth() const { return sceneDepth_.id() != 0; }
  // The passes over the 3D picture — the targets', or `given` (passesOver()); false where the
  // scene has none (or upload() did not prepare them).
  bool draw(const Scene& scene, SceneGpu& gpu, const FrameTargets& targets, const Texture2D* given,
            RenderStats& stats);
  bool drawn() const { return drawn_; }
  const Framebuffer& output() const { return output_; }  // the last pass's picture, RGBA8
  // A picture of the 3D part from elsewhere (linear RGB, top row first) as a texture.
  const Texture2D& give(const ImageF& linear);
  void forget() { drawn_ = false; }

 private:
  // A texture channel's texture: the texture, upright (vflip), decoded from sRGB.
  using ChannelKey = std::tuple<int, bool, bool>;
  static ChannelKey channelKey(const Scene& scene, const PassChannel& c);
  void bindChannels(const Scene& scene, size_t i, SceneGpu& gpu, const FrameTargets& targets,
                    const Texture2D* given, FeedContext& context) const;
  void prepareChannels(const Scene& scene);
  void showKeys(const KeyRows& keys);
  void prepareVolumes(const Scene& scene);
  Result<void> addBuffers(const ScreenPass& pass, int width, int height);
  Result<void> prepareTargets(const Scene& scene, const FrameTargets& targets);
  const ProgramFeeds* feedsFor(Program& program, const Scene& scene, size_t i, SceneGpu& gpu);
  bool drawPass(const Scene& scene, size_t i, SceneGpu& gpu, const FrameTargets& targets,
                const Texture2D* given, RenderStats& stats);

  std::vector<std::array<Framebuffer, 2>> buffers_;  // a picture-sized pass's
  std::vector<std::array<CubeTarget, 2>> cubes_;     // a cube-map pass's
  std::vector<int> latest_;  // which of a pass's two buffers holds its latest
  std::map<ChannelKey, Texture2D> channelTextures_;   // texture channels
  std::vector<std::array<SamplerName, 4>> samplers_;  // per pass and channel: its settings, or 0
  std::vector<bool> mipmapped_;                       // per pass: read through mipmaps
  std::vector<TextureName> volumes_;                  // Scene::volumes as 3D textures
  Texture2D keyboard_;      // Shadertoy's keyboard channel: the keys' first three rows
  Texture2D keyboardAll_;   // the shader-toy extension's iKeyboard: all four
  KeyRows keysShown_;       // what they hold
  Texture2D given_;         // passesOver's picture, in place of the 3D one
  Framebuffer sceneDepth_;  // the "scene.depth" channel: the 3D depth, copied
  Framebuffer output_;
  bool drawn_ = false;
  ScreenQuad quad_;
};

}  // namespace shadelab
