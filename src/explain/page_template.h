// A page from a template file (Mustache's tags, a subset): `{{name}}` the value HTML-escaped,
// `{{{name}}}` as it is, `{{#name}}...{{/name}}` once per element of an array (once with an
// object, once for true; never for false, null, "", an empty array or a missing name),
// `{{^name}}...{{/name}}` only where that section would not show. A name is looked up from the
// innermost section outward; `{{.}}` is the element itself. The report templates ship with the
// lab (explain/grade_report.html).
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "base/error.h"

namespace shadelab {

// Fails on a tag that is not closed or a section closed by another name, with its line.
Result<std::string> renderTemplate(std::string_view text, const nlohmann::ordered_json& values,
                                   const std::string& name = "template");
// Text with <, >, & and " escaped for HTML.
std::string htmlEscaped(std::string_view s);

}  // namespace shadelab
