// The BRDF lab's plots (docs/explain.md, "The BRDF lab"), BRDF Explorer's views drawn on a
// canvas: the lobe in the plane of incidence for light at 0, 30, 60 and 80 degrees (polar), the
// directional albedo against the view angle, and the theta_h / theta_d image slice (phi_d 90
// degrees, shaded 1 - exp(-pi f_r): a white Lambert 0.63). f_r throughout: per steradian, without the cosine.
#pragma once

#include <vector>

#include "explain/brdf_analysis.h"
#include "explain/plot_canvas.h"

namespace shadelab {

inline constexpr float kPolarIncidence[] = {0.0f, 30.0f, 60.0f, 80.0f};
inline constexpr int kPolarSteps = 181;  // V from -90 to 90 degrees in the xz-plane
inline constexpr int kSliceSize = 128;   // theta_h and theta_d, each 0 to 90 degrees
inline constexpr float kLobeIncidence = 45.0f;
inline constexpr int kLobeRings = 32, kLobeSegments = 64;  // the 3D lobe's V: theta by phi

struct BrdfPlotData {
  std::vector<std::vector<glm::vec3>> polar;  // [incidence][step], f_r
  std::vector<glm::vec3> slice;               // [theta_d row * kSliceSize + theta_h column], f_r
  // f_r for L at kLobeIncidence and V at ring r (theta 90 r / kLobeRings), segment s (phi 360 s /
  // kLobeSegments), [r * (kLobeSegments + 1) + s]; ring 0 is V = N.
  std::vector<glm::vec3> lobe;
};

// L at incidence theta (on the -x side, phi 180) and V at polar-plot step s.
DirectionPair polarPair(float incidence, int step);
// Rusinkiewicz's half-angle coordinates: H at theta_h in the xz-plane, the difference vector at
// theta_d and phi_d about it.
DirectionPair halfAnglePair(float thetaH, float thetaD, float phiD);
// The view direction of the 3D lobe's grid point (ring, segment).
glm::vec3 lobeDirection(int ring, int segment);

// Every value the plots need, through f in one call.
Result<BrdfPlotData> measurePlots(const BrdfFunction& f);

// Luminance (Rec. 709) of an RGB value.
float luminance(const glm::vec3& rgb);

// Each panel drawn into a canvas of its own, size x size.
Canvas polarPanel(const BrdfPlotData& data, int size);
Canvas albedoPanel(const BrdfPhysics& physics, int size);
Canvas slicePanel(const BrdfPlotData& data, int size);

}  // namespace shadelab
