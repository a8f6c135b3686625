// The rasterizer's one table from a Technique to its program and the pass that draws it.
#pragma once

#include <string>

#include "scene/material.h"

namespace shadelab {

enum class RasterPass {
  Opaque,  // passOpaque
  Mirror,  // passMirrors: a planar mirror's surface over the reflected scene
  Fur,     // passFur: shells, blended, after the sky
};

// The files of the program that draws `material`: shaders/<name>.vert + .frag for the built-in
// techniques, the material's own files for Technique::Custom.
struct ProgramFiles {
  std::string vertex, fragment;
  auto operator<=>(const ProgramFiles&) const = default;
};
ProgramFiles programFiles(const Material& material);
RasterPass rasterPass(Technique technique);

}  // namespace shadelab
