// The rasterizer: uploads a Scene and draws it as a sequence of passes (shadows -> mirrors ->
// opaque -> sky -> fur -> the MSAA resolve; the post pass only for a linear target).
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/image.h"
#include "gpu/buffer.h"
#include "gpu/cubemap.h"
#include "gpu/framebuffer.h"
#include "gpu/program.h"
#include "gpu/shadow_maps.h"
#include "gpu/texture.h"
#include "raster/blocks.h"
#include "raster/feeds.h"
#include "raster/techniques.h"
#include "scene/plane.h"
#include "scene/scene.h"

namespace shadelab {

// What a node without a material draws with.
inline const Material kDefaultMaterial{};

struct RendererDesc {
  std::string shaderDir;  // required: where <shader>.vert/.frag live
  // A custom shader's uniform or attribute that nothing feeds (raster/feeds.h) fails upload()
  // instead of being a warning (for grading).
  bool strictFeeds = false;
  int width = 1280;
  int height = 720;
  int msaa = 0;  // samples per pixel; 1 turns multisampling off; 0: resolveMsaa's default
  bool furInstancing = true;  // all of a fur's shells in one instanced draw; off: one draw each
  // Shells facing away are culled: they lie behind the skin, which hides them anyway, but with
  // the shader's discard the depth test comes too late to save their shading. Off: the plain
  // method, every shell triangle shaded.
  bool furCullBackShells = true;
  // Keep the linear RGBA16F target and the post pass that clamps and sRGB-encodes it into the
  // output: readbackLinear() then reads more than 8 bits. Off (the default): the scene is drawn
  // straight into an sRGB8 target, encoded on every write by GL_FRAMEBUFFER_SRGB (blending and
  // the MSAA resolve in linear light), with no full-screen pass — the same picture, cheaper
  // (docs/architecture.md has the cost). WebGL2 always takes the linear
  // target: it cannot copy an sRGB target's bytes to the canvas unconverted.
  bool linearTarget = false;
  // With msaa > 1, a fur's shells (all but its skin) are drawn after the resolve, into the
  // one-sample target with the resolved depth: a shell's strands come from its texture, not its
  // edges, so multisampling them hardly changed the picture and cost most of the frame (every
  // shell fragment blended per sample). The skin stays multisampled. Off: the
  // shells are drawn into the multisampled target before the resolve.
  bool furShellsAfterResolve = true;
  // With msaa > 1, the resolve is a pass of our own (shaders/resolve.frag, the mean of each
  // pixel's samples in linear light), where the driver has multisample textures of that many
  // samples (not on WebGL2). llvmpipe compiles the driver's blit at its first use in every
  // process; its shader cache holds ours. The same bytes on llvmpipe.
  // Off: the driver's blit.
  bool resolvePass = true;
  // What rewrites every program's text before it compiles (explain/instrument.h): `check`'s
  // endless-loop probe (the picture is then nothing to look at), `--watch` (with linearTarget
  // and msaa 1, readbackLinear() reads the watched value per pixel, RGBA16F: half precision).
  std::vector<ShaderInstrument> instruments;
};

// A Mesh in GPU buffers: positions, normals, UVs, tangents, colors (at the attribute locations
// of shaders/common/abi.h: SHADELAB_ATTRIBUTE_*), indices.

struct GpuMesh {
  VertexArray vao;
  Buffer positions, normals, uvs, tangents, bitangents, colors, indices;
  GLsizei indexCount = 0;
  static GpuMesh create(const Mesh& mesh);
  void draw() const;
  void drawInstanced(int instances) const;
};

// What one sub-pass draws with: the camera, and for a mirror's reflection the mirroring of the
// world and the clip plane that keeps only what lies behind the mirror.
struct RenderView {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 eye{0.0f};
  glm::mat4 mirror{1.0f};           // world -> mirrored world (identity: the direct view)
  glm::vec4 clipPlane{0, 0, 0, 1};  // world space; geometry where dot(plane, x) < 0 is cut
  int skipNode = -1;                // a mirror does not reflect itself (index in drawables)
};

// Whether no pixel of a view `height` pixels high through `projection` can minify a cube map of
// `faceSize` texels a side (the sky pass then reads level 0 alone: the same picture, cheaper).
bool skyMagnified(int faceSize, const glm::mat4& projection, int height);

// The shadow map layers a light of this type needs: a point light's six cube faces, else one.
int shadowLayers(LightType type);

// What the last render() submitted.
struct RenderStats {
  int drawCalls = 0;
  uint64_t triangles = 0;  // instances counted
};

// A custom shader's own uniform (a Param's value, a material's "uniforms"), converted to the
// type the shader declares it with; a uniform the program lacks is ignored, as GL does.
void setCustomUniform(Program& program, const std::string& name, const UniformValue& value);

class Renderer {
 public:
  // Needs a current GL context; fails on bad sizes, sample counts or post/sky shaders.
  static Result<Renderer> create(const RendererDesc& desc);

  // Uploads meshes, textures and the environment and builds every program the materials'
  // techniques need. Call again when the scene's meshes, textures, techniques or environment
  // change; transforms, lights, camera and material parameters may change freely. Fails on more
  // than kMaxLights lights, a planar mirror whose mesh is not flat, or fur without shells.
  Result<void> upload(const Scene& scene);
  // Rebuilds every program from its files; on failure the old programs stay in use.
  Result<void> reloadShaders();
  // Every file the programs were built from (includes too): what a live editor should watch.
  std::vector<std::string> shaderFiles() const;

  // Draws the scene into the output target: an sRGB8 target encoded on write (or, for a linear
  // target, RGBA16F then the post pass), resolved where multisampled.
  void render(const Scene& scene);
  // The last render, RGB8 sRGB, top row first.
  Image8 readback() const;
  // The last render in linear RGB, top row first: before the post pass, unclamped, with
  // `linearTarget`; else the output's 8-bit sRGB decoded.
  ImageF readbackLinear() const;
  // The scene's screen passes over another renderer's picture of its 3D part (the tracer's:
  // `linear`, RGB, top row first, the picture's size) as their "scene" channel: what render()
  // then readback() give with this one's. The scene must have been uploaded.
  Image8 passesOver(const Scene& scene, const ImageF& linear);

  const RenderStats& stats() const { return stats_; }
  // What upload() found unfed in the custom shaders ("file:line: uniform 'x' is never set: ..."),
  // and, for each custom program, what feeds each of its uniforms and attributes.
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::vector<std::string> feedReport() const;
  // Called as each pass of render() ends — "shadows", "clear", "mirrors", "opaque", "sky",
  // "fur", "debug", "resolve", "post" — for `bench --passes`, which finishes the GL work there and
  // reads the clock. Empty (the default): nothing is called.
  void setPassObserver(std::function<void(const char* pass)> observer) {
    passObserver_ = std::move(observer);
  }
  int width() const { return desc_.width; }
  int msaa() const { return desc_.msaa; }  // the samples per pixel drawn (0 resolved)
  int height() const { return desc_.height; }
  // The picture, sRGB bytes (the window and readback() read it).
  const Framebuffer& output() const {
    if (passesDrawn_) return passOutput_;  // the last screen pass's picture
    return target_ != Target::Linear && desc_.msaa == 1 ? sceneTarget_ : output_;
  }

 private:
  // A node to draw this frame, with its world transform (flattened from the scene graph).
  struct Drawable {
    const Node* node;
    glm::mat4 world;
    const Material* material;
    int materialSlot;  // its MaterialBlock in materialBlocks_
    RasterPass pass;
    Plane plane;  // world space, mirrors only
  };

  // Texture units every program's samplers use: one sampler type per unit.
  // (shaders/common/abi.h: SHADELAB_UNIT_*)
  static constexpr int kUnitTexture = SHADELAB_UNIT_PIXELS,
                       kUnitEnvironment = SHADELAB_UNIT_ENVIRONMENT,
                       kUnitReflection = SHADELAB_UNIT_REFLECTION,
                       kUnitNormalMap = SHADELAB_UNIT_NORMAL_MAP,
                       kUnitStrands = SHADELAB_UNIT_STRANDS, kUnitEmissive = SHADELAB_UNIT_EMISSIVE,
                       kUnitShadowMaps = SHADELAB_UNIT_SHADOW_MAPS,
                       kUnitShadowDepths = SHADELAB_UNIT_SHADOW_DEPTHS,
                       kUnitSceneSamples = SHADELAB_UNIT_SCENE_SAMPLES;

  Result<Program> loadProgram(const ProgramFiles& files) const;
  // Every program, or the first error (then nothing changes).
  Result<std::map<ProgramFiles, Program>> loadPrograms(
      const std::vector<ProgramFiles>& files) const;
  // In the frame's variant (shadows, lights, debug view) and the draw's (SHADELAB_MIRROR_*).
  Program& programFor(const Material& material, int mirrorMode = SHADELAB_MIRROR_SURFACE);
  std::vector<ProgramFiles> sceneProgramFiles(const Scene& scene, FrameFeatures features) const;
  FrameFeatures ensurePrograms(const Scene& scene);
  Result<void> ensureReflectionTarget();
  // The meshes, their boxes, the textures and the environment onto the GPU.
  void uploadData(const Scene& scene);
  std::vector<Drawable> collect(const Scene& scene) const;

  void passMirrors(const Scene& scene, const RenderView& direct,
                   const std::vector<Drawable>& drawables);
  void passMirrorTextures(const Scene& scene, const RenderView& direct,
                          const std::vector<Drawable>& drawables, const std::vector<int>& mirrors);
  void drawReflection(const Scene& scene, const RenderView& direct,
                      const std::vector<Drawable>& drawables, int mirror);
  void passOpaque(const RenderView& view, const std::vector<Drawable>& drawables);
  void passSky(const RenderView& view);  // the view block holds its transform
  // Which of a fur's layers passFur draws: all of them, its skin (shell 0) or its shells.
  enum class FurLayers { All, Skin, Shells };
  void passFur(const Scene& scene, const RenderView& view, const std::vector<Drawable>& drawables,
               FurLayers layers = FurLayers::All);
  // Everything but the mirrors' own surfaces: opaque, sky, fur.
  void drawWorld(const Scene& scene, const RenderView& view,
                 const std::vector<Drawable>& drawables);
  void passPost();
  void passClear(const Scene& scene);
  void passWorld(const Scene& scene, const RenderView& direct,
                 const std::vector<Drawable>& drawables, bool debugView, bool furLate);
  // sceneTarget_ resolved into `target` (and its depth with `depthToo`): by the resolve pass where
  // there is one, else by a blit.
  void resolveSamples(const Framebuffer& target, bool depthToo);
  ProgramFiles resolveFiles() const;
  // The shadow maps of the lights that are on, when the scene has shadows (renderer_shadows.cpp).
  void passShadows(const Scene& scene, const std::vector<Drawable>& drawables);
  // The shadow program and maps, made or resized for these lights; false where the driver refuses.
  bool prepareShadowMaps(const ShadowSettings& settings, const std::vector<Light>& lights);
  // Fills and binds the shadow block for `view` and binds the maps.
  void setShadowView(const RenderView& view);
  Bounds worldBounds(const std::vector<Drawable>& drawables) const;
  // The shadow debug views (renderer_debug.cpp): map and mask replace the picture, the frusta
  // are drawn over it.
  void passShadowDebug(const Scene& scene, const std::vector<Drawable>& drawables);
  Program* debugProgram(const ProgramFiles& files);  // made on first use; null should it fail
  std::vector<std::string> debugDefines() const;
  int debugLight(const Scene& scene) const;  // the shown light, among those with maps

  // Fills and binds the view and lights blocks for `view`.
  void setView(const Scene& scene, const RenderView& view);
  // One MaterialBlock per material (and the default one, last), bound per draw.
  void uploadMaterials(const Scene& scene);
  void draw(const Drawable& d, const RenderView& view, int mirrorMode);
  void count(const GpuMesh& mesh, int instances = 1);
  static void setFrontFace(const glm::mat4& world);  // clockwise where `world` mirrors
  static void setTransforms(Program& program, const glm::mat4& viewProj, const glm::mat4& world);
  // Binds the drawable's material block range and its textures.
  void bindMaterial(const Drawable& d);

  // The frame's target: Linear (RGBA16F, resolve, post pass), Srgb (an sRGB8 target encoded on
  // write, no post pass), Display (RGBA8, stored as the shaders write: Scene::output).
  enum class Target { Linear, Srgb, Display };
  Target targetFor(const Scene& scene, bool stencilMirrors) const;
  // Makes the scene's target and the output for `target` (no-op when made); `resolveDepth`: the
  // resolve's target has a depth buffer too (fur's shells are drawn there after the resolve).
  Result<void> ensureTargets(Target target, bool resolveDepth);

  RendererDesc desc_;
  // Linear with RendererDesc::linearTarget, on WebGL2, or for a scene with stencil mirrors;
  // Display for a scene whose shaders encode their output; else Srgb.
  Target target_ = Target::Linear;
  bool resolveDepth_ = false;  // the scene has fur, drawn after an MSAA resolve
  Framebuffer sceneTarget_;    // what the scene is drawn into: multisampled when msaa > 1; RGBA16F,
                               // sRGB8 or RGBA8
  Framebuffer resolved_;       // Linear and msaa > 1: sceneTarget_ resolved, for the post pass
  Framebuffer output_;  // RGBA8 from the post pass; else sceneTarget_'s resolve (none at 1 sample:
                        // sceneTarget_ is the output)
  Framebuffer reflectionMsaa_;  // MirrorMethod::Texture: the mirrored scene, made on first use
  Framebuffer reflection_;      // ... resolved into a texture the mirror samples
  ScreenQuad quad_;
  Program post_;
  bool resolvePass_ = false;  // RendererDesc::resolvePass, where the driver can
  Program resolve_;           // ... shaders/resolve.frag
  Program sky_;
  Texture2D white_;
  Cubemap black_;  // bound when the scene has no environment
  Cubemap environment_;
  bool hasEnvironment_ = false;
  std::vector<GpuMesh> meshes_;
  std::vector<Plane> meshPlanes_;  // by mesh: its plane where a planar mirror uses it
  std::vector<Texture2D> textures_;
  std::map<ProgramFiles, Program> programs_;  // by the files of each technique's program
  Buffer viewBlock_, lightsBlock_, materialBlocks_, shadowBlock_;
  Program shadowProgram_;  // made on the first frame with shadows
  static inline const ProgramFiles kShadowProgram{"shadow.vert", "shadow.frag"};
  ShadowMaps shadowMaps_;
  ShadowMaps noShadowMaps_;  // 1 texel, bound when there are none (the sampler wants a texture)
  ShadowBlock shadows_;
  int shadowLights_ = 0;                             // lights with maps this frame
  std::array<LightType, kMaxLights> shadowTypes_{};  // ... and their types
  std::map<ProgramFiles, Program> debugPrograms_;    // the shadow debug views', on first use
  Buffer frustumLines_;                              // shadow.debug=frustum: the edges
  VertexArray frustumArray_;
  FrameFeatures features_;        // what this frame's programs compile in (shadows, light types)
  FrameFeatures uploadFeatures_;  // what upload() compiled
  std::vector<Bounds> meshBounds_;
  size_t materialStride_ = 0;  // bytes between MaterialBlocks, as the driver aligns ranges
  RenderStats stats_;
  // Custom programs' feeds, by program and material slot (raster/feeds.h), made at upload and
  // for a program made later on first use; the frame's lights (on, exposed) and scene for them.
  std::map<std::pair<GLuint, int>, ProgramFeeds> feeds_;
  std::vector<std::string> warnings_;
  std::vector<Light> frameLights_;
  const Scene* frameScene_ = nullptr;
  Result<const ProgramFeeds*> feedsFor(Program& program, const Material& material, int slot);
  Result<void> resolveSceneFeeds(const Scene& scene);
  // Screen passes (renderer_passes.cpp): their programs, feeds and buffers, and drawing them.
  static ProgramFiles passFiles(const ScreenPass& pass);
  static Material passMaterial(const ScreenPass& pass);
  Result<void> preparePasses(const Scene& scene);
  const Texture2D& scenePicture() const;
  void passScreen(const Scene& scene);
  std::vector<std::array<Framebuffer, 2>> passBuffers_;
  std::vector<int> passLatest_;  // which of a pass's two buffers holds its latest output
  std::map<int, Texture2D> channelTextures_;  // texture channels, upright
  Texture2D givenPicture_;                    // passesOver's picture, in place of the 3D one
  bool pictureGiven_ = false;
  Framebuffer sceneDepth_;   // the "scene.depth" channel: the 3D picture's depth, copied
  bool skipPasses_ = false;  // render() draws the 3D part alone (passesOver's depth)
  Framebuffer passOutput_;
  bool passesDrawn_ = false;
  void applyCustomFeeds(Program& program, const Drawable& d, const RenderView& view);
  std::function<void(const char*)> passObserver_;
  void passDone(const char* pass);
};

}  // namespace shadelab
