// GLSL source assembly: `#include "file"` with `#line` so errors name the right file and line.
#pragma once

#include <string>
#include <vector>

#include "base/error.h"

namespace shadelab {

inline constexpr const char* kGlslVersion = "#version 330 core";

struct ShaderSource {
  std::string text;                // ready for glShaderSource
  std::vector<std::string> files;  // files[i] is source-string number i in #line and in logs
};

// Loads `dir/file`, which must start with `#version 330 core`, and splices in every
// `#include "name"` (relative to the including file, then to `dir`; each file once).
Result<ShaderSource> loadShaderSource(const std::string& dir, const std::string& file);

// Rewrites a driver's compile log so that each "0:12(5): error: ..." (Mesa), "0(12) : error ..."
// (NVIDIA) or "ERROR: 0:12: ..." (AMD, Intel) names the file: "dir/x.frag:12: error: ...".
std::string translateShaderLog(const std::string& log, const std::vector<std::string>& files);

}  // namespace shadelab
