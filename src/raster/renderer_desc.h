// What a Renderer is made with (raster/renderer.h): the shaders' folder, the target's size and
// samples, and the switches between a cheaper and a plainer way to draw the same picture.
#pragma once

#include <string>
#include <vector>

#include "gpu/program.h"

namespace shadelab {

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

}  // namespace shadelab
