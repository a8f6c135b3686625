// Disney's BRDF Explorer's analytic `.brdf` files (github: wdas/brdf, BRDFBase::loadBRDF), read
// as that tool reads them: the first line's first word `analytic`; then lines, trimmed, blank
// ones and those starting with '#' skipped (inside the shader too: a '#' line is a comment
// there, not a preprocessor line); sections between `::begin NAME` and `::end NAME`, not nested.
// `parameters` holds `float NAME MIN MAX DEFAULT`, `bool NAME DEFAULT` (0 or 1) and
// `color NAME R G B`, each a uniform of the shader; `shader` holds GLSL defining
// `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`, f_r per steradian without the cosine;
// `isFunc` (an importance sampler) is kept; other sections are skipped with a warning, as there.
// Where that tool accepts a file silently wrong (a parameter missing its default, a section
// left open), this parser gives one line naming the file and line.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "base/error.h"

namespace shadelab {

struct BrdfParameter {
  enum class Type { Float, Bool, Color };
  Type type = Type::Float;
  std::string name;
  float min = 0.0f, max = 1.0f;  // a float's range (a color's channels: 0 to 1)
  glm::vec3 value{0.0f};         // the default: x for a float, 0 or 1 for a bool
  int line = 0;                  // in the file
};

struct BrdfFile {
  std::string path;
  std::vector<BrdfParameter> parameters;
  // The shader section as GLSL: every line from `::begin shader` to `::end shader` in place
  // (skipped ones blank), so that line k of it is line shaderLine + k - 1 of the file.
  std::string shader;
  int shaderLine = 0;
  std::string importanceSampler;      // the isFunc section, where there is one
  std::vector<std::string> warnings;  // "file:line: ...", once each
};

// The file's text parsed; fails with "PATH:LINE: what, expected what" (one line).
Result<BrdfFile> parseBrdfFile(std::string_view text, const std::string& path);
// The file read and parsed.
Result<BrdfFile> loadBrdfFile(const std::string& path);

// The uniforms BRDF Explorer declares for the parameters (`uniform float NAME;` ...), a line
// each, in the file's order.
std::string brdfUniforms(const BrdfFile& file);

}  // namespace shadelab
