// The frame's targets (frame_targets.cpp): what the scene is drawn into, its MSAA resolve, the
// post pass that encodes a linear target, and the output the picture is read from.
#pragma once

#include <map>
#include <vector>

#include "base/image.h"
#include "gpu/framebuffer.h"
#include "gpu/program.h"
#include "raster/renderer_desc.h"
#include "raster/scene_gpu.h"

namespace shadelab {

class FrameTargets {
 public:
  // The frame's target: Linear (RGBA16F, resolve, post pass), Srgb (an sRGB8 target encoded on
  // write, no post pass), Display (RGBA8, stored as the shaders write: Scene::output).
  enum class Target { Linear, Srgb, Display };

  // `desc.msaa` resolved; the resolve is a pass of ours where the driver can (resolvePass).
  static FrameTargets create(const RendererDesc& desc);
  static inline const ProgramFiles kPost{"post.vert", "post.frag"};
  std::vector<ProgramFiles> programFiles() const;  // the post pass's, and the resolve's
  void adopt(std::map<ProgramFiles, Program>& programs);
  std::vector<const Program*> programs() const;

  // Linear with RendererDesc::linearTarget, on WebGL2, or for a scene with stencil mirrors;
  // Display for a scene whose shaders encode their output; else Srgb.
  Target targetFor(const Scene& scene, bool stencilMirrors) const;
  // Makes the scene's target and the output for `target` (no-op when made); `resolveDepth`: the
  // resolve's target has a depth buffer too (fur's shells are drawn there after the resolve).
  Result<void> ensure(Target target, bool resolveDepth);
  Target target() const { return target_; }
  bool resolveDepth() const { return resolveDepth_; }

  // The scene's target bound and cleared to the background (sRGB encoding on for Srgb).
  void clear(const Scene& scene) const;
  // Where the resolve goes: the linear picture before the post pass, or the output.
  const Framebuffer& resolved() const { return target_ == Target::Linear ? resolved_ : output_; }
  // The scene's target resolved into resolved() (and its depth with `depthToo`).
  void resolve(bool depthToo) const;
  // Resolved linear HDR -> output: clamp and sRGB-encode (shaders/post.frag).
  void post(RenderStats& stats) const;

  const Framebuffer& scene() const { return sceneTarget_; }  // multisampled when msaa > 1
  // The 3D picture: in the output (sRGB bytes), or linear before the post pass.
  const Framebuffer& output() const {
    return target_ != Target::Linear && desc_.msaa == 1 ? sceneTarget_ : output_;
  }
  const Framebuffer& linear() const { return desc_.msaa > 1 ? resolved_ : sceneTarget_; }
  const RendererDesc& desc() const { return desc_; }

 private:
  ProgramFiles resolveFiles() const;

  RendererDesc desc_;
  Target target_ = Target::Linear;
  bool resolveDepth_ = false;  // the scene has fur, drawn after an MSAA resolve
  Framebuffer sceneTarget_;    // what the scene is drawn into: multisampled when msaa > 1; RGBA16F,
                               // sRGB8 or RGBA8
  Framebuffer resolved_;       // Linear and msaa > 1: sceneTarget_ resolved, for the post pass
  Framebuffer output_;  // RGBA8 from the post pass; else sceneTarget_'s resolve (none at 1 sample:
                        // sceneTarget_ is the output)
  ScreenQuad quad_;
  Program post_;
  bool resolvePass_ = false;  // RendererDesc::resolvePass, where the driver can
  Program resolve_;           // ... shaders/resolve.frag
};

}  // namespace shadelab
