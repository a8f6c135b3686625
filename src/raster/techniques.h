// The rasterizer's one table from a Technique to its program and the pass that draws it.
#pragma once

#include <string>
#include <tuple>
#include <vector>

#include "base/shader_abi.h"
#include "scene/material.h"

namespace shadelab {

enum class RasterPass {
  Opaque,  // passOpaque
  Mirror,  // passMirrors: a planar mirror's surface over the reflected scene
  Fur,     // passFur: shells, blended, after the sky
};

// A program: its two files and the features compiled in. On llvmpipe every branch of a shader
// runs (masked), so a feature a draw does not use costs its full price unless it is left out
// at compile time: SHADELAB_SHADOWS (shadow-map lookups), SHADELAB_LIGHT_TYPES (spot cones and
// directional lights), SHADELAB_SOFT_SHADOWS (area lights' blocker search and wide filter),
// SHADELAB_EMISSION (the emission term), SHADELAB_DEBUG_VIEW (a debug view instead of shading);
// and the material's choices (the specular model, Fresnel, the normal map's settings, a
// mirror's mode).
struct ProgramFiles {
  std::string vertex, fragment;
  std::vector<std::string> defines;  // "NAME" becomes "#define NAME 1" after #version,
                                     // "NAME VALUE" "#define NAME VALUE"
  // A custom program's attributes bound by name: "name=location" (raster/feeds.h).
  std::vector<std::string> attributes;
  bool operator==(const ProgramFiles&) const = default;
  // (Not a defaulted <=>: the web build's libc++ 13 has no <=> for std::string.)
  bool operator<(const ProgramFiles& o) const {
    return std::tie(vertex, fragment, defines, attributes) <
           std::tie(o.vertex, o.fragment, o.defines, o.attributes);
  }
};
// What a frame's lights ask of every program.
struct FrameFeatures {
  bool shadows = false;      // the scene's shadows are on
  bool lightTypes = false;   // a light that is on is a spot or directional
  bool softShadows = false;  // with shadows, a light that is on has a radius (an area light)
  // The lights that are on, written into the lit programs as SHADELAB_LIGHT_COUNT so that the
  // compiler knows the light loop's length (within noise on llvmpipe; a GPU's compiler can
  // unroll it); -1: not written, the shaders loop to the lights block's lightCount.
  int lightCount = -1;
  int debugView = SHADELAB_DEBUG_SHADED;  // Scene::debugView
  auto operator<=>(const FrameFeatures&) const = default;
};
struct Scene;
// What the scene's lights and settings ask of this frame's programs.
FrameFeatures frameFeatures(const Scene& scene);
// What one draw of a material compiles in besides the frame's features.
struct DrawFeatures {
  int normalMapChannels = 3;                 // the bound normal map's (2: z rebuilt)
  int mirrorMode = SHADELAB_MIRROR_SURFACE;  // a planar mirror's: SHADELAB_MIRROR_*
};
// The program that draws `material`: shaders/<name>.vert + .frag for the built-in techniques
// (kSurfaceVertexShader for the lit ones), the material's own files for Technique::Custom.
ProgramFiles programFiles(const Material& material, FrameFeatures features = {},
                          DrawFeatures draw = {});
RasterPass rasterPass(Technique technique);

}  // namespace shadelab
