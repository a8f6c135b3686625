// The BRDF lab's pictures (docs/explain.md, "The BRDF lab"): the brdf on a lit sphere (the
// rasterizer, with the shader as it is), its 3D lobe for one incidence (a mesh drawn by the
// rasterizer), and a lit teapot traced with the shader run on the tracer's hits.
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "base/image.h"
#include "explain/brdf_plots.h"
#include "scene/scene.h"

namespace shadelab {

// Each needs a current GL context; size x size pixels, RGB8 sRGB.
Result<Image8> litSphere(const Scene& sphere, const std::string& shaderDir, int size);
Result<Image8> lobePicture(const BrdfPlotData& data, const std::string& shaderDir, int size);
// `notes`: what the records pass reads otherwise than the rasterizer (once each).
Result<Image8> tracedTeapot(const Scene& teapot, const std::string& shaderDir, int size, int spp,
                            std::vector<std::string>* notes);

// The 3D lobe's mesh: V scaled by f_r's luminance over its largest, z up, colored by it.
Mesh lobeMesh(const BrdfPlotData& data);

}  // namespace shadelab
