// The probe of a pixel whose material its own shader shades (raster/pass_records.h): each
// light's brdf(s, l) as the shader computes it on the tracer's hit there, and what the shader
// writes, in place of the C++ Lambert terms trace/probe.h would give it.
#pragma once

#include <string>

#include <glm/vec2.hpp>

#include "base/error.h"
#include "base/hit_records.h"
#include "scene/scene.h"
#include "trace/probe.h"

namespace shadelab {

// Fills `p` (probePixel's of that pixel) where `own` shades its material; leaves it as it is
// otherwise. On the thread of `own`'s GL context.
Result<void> probeOwnShader(const Scene& scene, RecordShader& own, glm::ivec2 size,
                            glm::ivec2 pixel, PixelProbe& p);
// The same with the scene's own records pass (explain/shaded_trace.h: a GL context made where
// none is current).
Result<void> probeOwnShader(const Scene& scene, const std::string& shaderDir, glm::ivec2 size,
                            glm::ivec2 pixel, PixelProbe& p);

}  // namespace shadelab
