// `grade --rubric rubric.json` (docs/explain.md, "Points"): points per property (all or nothing,
// or partial), points for the mean FLIP below thresholds, points for handing anything in, and a
// cap on what a submission that does not compile, crashes or times out can score.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "base/error.h"

namespace shadelab {

struct Rubric {
  struct PropertyPoints {
    std::string name;  // a property of `check` ("falloff", "reciprocal")
    double points = 0.0;
    // Failed: points times the share of what it compared that was within the tolerance (the
    // object's pixels, a brdf's direction pairs); else all or nothing.
    bool partial = false;
  };
  struct FlipPoints {
    double below = 0.0;  // mean FLIP at most this
    double points = 0.0;
  };
  std::vector<PropertyPoints> properties;
  std::vector<FlipPoints> flip;  // the best-paying threshold met counts, once
  double submitted = 0.0;        // for handing in a submission at all
  double cap = -1.0;             // the most an erring submission scores; < 0: no cap
  double max() const;
};

// Reads and checks the file: one line naming it, the place and what was expected, on error.
Result<Rubric> loadRubric(const std::string& path);
Result<Rubric> parseRubric(const std::string& text, const std::string& path);

// The row (a submission's, as the worker wrote it) with "score", "max" and "items" added: one
// item a rubric entry, {"name", "points", "max", "status", "output"}.
void scoreRow(const Rubric& rubric, nlohmann::ordered_json& row);

}  // namespace shadelab
