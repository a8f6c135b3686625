// The BRDF lab's measurements (docs/explain.md, "The BRDF lab"): a brdf's directional albedo,
// its reciprocity, its sign, its finiteness and its horizon, from its values over directions.
// The frame is the and BRDF Explorer's: N = (0, 0, 1), X = (1, 0, 0), Y = (0, 1, 0).
// What gives the values (explain/brdf_eval.h: the driver, running the shader) is a function, so
// that the numbers here are tested on closed forms in C++ too.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "base/error.h"

namespace shadelab {

struct DirectionPair {
  glm::vec3 L, V;  // unit: toward the light, toward the eye
};

// What the lab's brdf(s, l) returns for each pair under a light of color 1 (rgb): pi f_r(L, V)
// max(N.L, 0) in the lecture's convention (docs/shading.md). out gets one value a pair.
using BrdfFunction = std::function<Result<void>(const std::vector<DirectionPair>& pairs,
                                                std::vector<glm::vec3>& out)>;

// A direction at polar angle theta from N and azimuth phi from X, in degrees.
glm::vec3 directionAt(float thetaDegrees, float phiDegrees);
// `count` directions spread evenly over the upper hemisphere (a Fibonacci lattice), the first
// N itself and the last eight grazing (89.99 degrees from N, every 45 degrees of azimuth).
std::vector<glm::vec3> spreadDirections(int count);

// f_r (per steradian, each channel) from a value the lab's brdf returned for a light at L.
glm::vec3 brdfValue(const glm::vec3& labValue, const glm::vec3& L);

struct AlbedoAngle {
  float theta = 0.0f;  // of V from N, in the xz-plane (degrees)
  glm::vec3 rgb{0.0f};
  // The estimate's own error, relative: the larger of |a(K) - a(K/2)| and |a(K/2) - a(K/4)|
  // over a(K) in the worst channel (absolute below an albedo of 0.01). Converged: at most the
  // tolerance, two refinements in a row.
  float error = 0.0f;
  int grid = 0;  // K: K x K directions of L
  bool converged = false;
};

// One direction pair and the value found there.
struct WorstPair {
  bool found = false;
  float value = 0.0f;
  DirectionPair at{};
};

struct BrdfPhysics {
  std::vector<AlbedoAngle> albedo;
  WorstPair reciprocity;  // value: max |f(L,V) - f(V,L)| / max(f(L,V), f(V,L)) over channels
  WorstPair minimum;      // the least f_r in any channel, L and V above the horizon
  int nonfinite = 0;      // NaN or Inf values, horizon and grazing pairs included
  WorstPair firstNonfinite;
  WorstPair horizon;  // the largest |value| the brdf returned with L or V below the horizon
  // The pairs past each property's limit (kBrdfReciprocity, kBrdfNegative, kBrdfHorizon).
  int nonreciprocal = 0, negative = 0, fromBelow = 0;
  size_t pairs = 0, belowPairs = 0;  // the spread set's pairs, and the horizon's
  size_t samples = 0;                // the brdf's evaluations in all
  int directions = 0;                // in the spread set whose pairs the reciprocity covers
};

// The limits `check --as brdf` judges by: f(L, V) = f(V, L) to 1e-3 relative; no f_r below
// -1e-6 per steradian; nothing above 1e-6 from below the horizon; an albedo at most 1 + 0.005
// (the estimator's own tolerance) in every channel at every angle.
inline constexpr float kBrdfReciprocity = 1e-3f;
inline constexpr float kBrdfNegative = -1e-6f;
inline constexpr float kBrdfHorizon = 1e-6f;
inline constexpr float kBrdfEnergy = 1.005f;

struct BrdfAnalysisDesc {
  // The albedo's view angles (degrees): the JSON's seven and the plot's in between.
  std::vector<float> albedoAngles = {0,  5,  10, 15, 20, 25, 30, 35, 40, 45,
                                     50, 55, 60, 65, 70, 75, 80, 85, 89};
  int directions = 512;      // the spread set: its pairs are the reciprocity's and the sign's
  float tolerance = 0.005f;  // the albedo's relative error to converge to
  int firstGrid = 64;  // the first K that may converge (it starts at firstGrid / 4 and doubles)
  int lastGrid = 512;
};

// Measures the brdf (every evaluation through `f`, batched).
Result<BrdfPhysics> analyzeBrdf(const BrdfFunction& f, const BrdfAnalysisDesc& desc = {});

// The albedo's quadrature for one view direction at grid K: L = reflect(-V, H) for H at the
// centres of K x K cells in (t, phi), theta_h = (pi / 2) t^2 — cells crowd toward H = N, the
// mirror direction, where specular lobes peak — each weighted by the solid angle of L it stands
// for: 4 (V.H) sin(theta_h) (d theta_h / dt) (2 pi) / K^2 (0 where V.H <= 0 or L is below the
// horizon). The albedo is the sum of weight * the lab's value over pi.
struct AlbedoGrid {
  std::vector<DirectionPair> pairs;
  std::vector<float> weights;
};
AlbedoGrid albedoGrid(const glm::vec3& V, int grid);

// "L (0.50, 0.00, 0.87), V (...)" and the angles: how a report names a pair.
std::string describePair(const DirectionPair& pair);

}  // namespace shadelab
