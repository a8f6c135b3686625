// The Utah teapot, tessellated from Newell's 32 bicubic Bezier patches.
#pragma once

#include "scene/mesh.h"
#include "scene/recipes.h"

namespace shadelab {

// y up, sitting on y = 0, spout toward +x, about 6.4 wide and 3.15 tall (Newell's units).
// Normals come from the patch derivatives; the poles (lid knob, bottom) use the limit normal.
// Each patch keeps its own vertices, so shared edges repeat positions; UVs are the patch (u, v).
Mesh createTeapot(const TeapotDesc& desc = {});

}  // namespace shadelab
