// What the BRDF lab says about a brdf: `brdf --json` (docs/explain.md, "The BRDF lab"), and the
// five properties `check --as brdf` judges, each naming its worst direction pair.
#pragma once

#include <string>
#include <vector>

#include "explain/brdf_analysis.h"
#include "explain/check.h"

namespace shadelab {

// finite, non-negative, horizon, reciprocal, energy: in the order they run.
std::vector<std::string> brdfPropertyNames();
std::vector<PropertyResult> brdfProperties(const BrdfPhysics& physics);
// The largest albedo over the angles and channels, and the angle it is at.
float largestAlbedo(const BrdfPhysics& physics, float* theta = nullptr);

// `brdf --json`: albedo, reciprocity, min, nonfinite, samples (the names), and the
// horizon, the estimator and the properties. `params`: the Params' values as "name=value".
std::string brdfReportJson(const BrdfPhysics& physics, const std::string& file,
                           const std::vector<std::string>& params);
// `brdf` without --json: a few lines, the albedo table and the properties.
std::vector<std::string> describeBrdf(const BrdfPhysics& physics);

}  // namespace shadelab
