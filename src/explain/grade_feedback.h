// `grade`'s page for one student (docs/explain.md, "Feedback"): <report>/<name>/feedback.html,
// opened from disk. Their picture beside the reference and the heat map; each failed property
// with its sentence and its two pictures; probe's terms at the pixel where they differ most,
// beside the tracer; for one that does not compile, the compiler's message at its line.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "base/error.h"

namespace shadelab {

struct FeedbackDesc {
  float flipMax = 0.05f;  // the pass mark
  std::string folder;     // the submission's report folder (its checks/ pictures)
};

Result<std::string> feedbackPage(const nlohmann::ordered_json& row, const FeedbackDesc& desc);
// The template's text (explain/feedback.html, compiled in).
extern const char* const kFeedbackTemplate;

}  // namespace shadelab
