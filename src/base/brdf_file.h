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

// A parameter's uniform is named with this prefix in the program (`ior` is
// shadelab_brdf_ior), so that no name of the lab's shaders (a material's `ior`, `shininess`)
// takes it; its Param keeps the parameter's name.
inline constexpr const char* kBrdfUniformPrefix = "shadelab_brdf_";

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

// The functions `source` defines at its top level, by name (once each).
std::vector<std::string> definedFunctions(const std::string& source);

// The file as a fragment shader on the lab's surface entry point (common/entry.glsl), line k of
// its shader at line k of the file (#line, file 0: the file is the program's main file):
//   brdf(s, l) = pi * BRDF(l.L, s.view, s.normal, s.tangent, s.bitangent) * max(N.L, 0) * l.color
// — f_r per steradian times the cosine, in the lecture's units, where Lambert has no 1/pi
// (docs/shading.md) — and each parameter an annotated uniform (a Param: panel, --set, page).
// The lab's own functions whose names the file uses (`labFunctions`: definedFunctions of
// common/entry.glsl) are renamed inside the lab's code alone, so that the file keeps its names.
std::string brdfEntryPoint(const BrdfFile& file, const std::vector<std::string>& labFunctions);
// The parameters' annotated uniforms alone, each at its parameter's line (blank lines between):
// what base/shader_params.h reads the file's Params from.
std::string brdfAnnotations(const BrdfFile& file);
// A shader file's text as base/shader_params.h reads its annotations: a .brdf's
// brdfAnnotations, any other file as it is.
Result<std::string> annotationText(std::string_view text, const std::string& path);

}  // namespace shadelab
