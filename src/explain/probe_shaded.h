// The probe of a pixel whose material its own shader shades (raster/pass_records.h): each
// light's brdf(s, l) as the shader computes it on the tracer's hit there, and what the shader
// writes, in place of the C++ Lambert terms trace/probe.h would give it.
#pragma once

#include <string>

#include <glm/vec2.hpp>

#include "base/error.h"
#include "scene/scene.h"
#include "trace/probe.h"

namespace shadelab {

// Fills `p` (probePixel's of that pixel) where its material is shaded by its own shader; leaves
// it as it is otherwise. Makes a GL context where none is current.
Result<void> probeOwnShader(const Scene& scene, const std::string& shaderDir, glm::ivec2 size,
                            glm::ivec2 pixel, PixelProbe& p);

}  // namespace shadelab
