// The feedback page's probe (explain/grade_feedback.h): the tracer's terms at the pixel where a
// submission's picture differs most from the reference, beside both renderers' values there.
#pragma once

#include <glm/vec2.hpp>

#include "explain/grade_submission.h"
#include "scene/scene.h"

namespace shadelab {

// Sets g.row["probe"] = {"pixel": [x, y], "lines": [...]} (probe's text), or "probe_error" where
// the pixel cannot be probed; the scene posed as graded. Traces the pixel's FLIP window alone.
void probeWorst(const Scene& scene, GradedSubmission& g, glm::ivec2 pixel, const GradeDesc& o);

}  // namespace shadelab
