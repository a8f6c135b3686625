// Shader programs loaded from files, with #include, file:line errors and cached uniform locations.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "base/error.h"
#include "base/shader_source.h"
#include "gpu/gl.h"

namespace shadelab {

// A program's assembled sources (with their #line directives) and the files each numbers.
struct ProgramSources {
  std::vector<std::string> texts;
  std::vector<std::vector<std::string>> files;
};

// A rewrite of a program's text before it compiles, for the tools that instrument shaders
// (explain/instrument.h: the loop guard, the watch). `files`, where set, reads the shader files
// its own way over the ones it is given (which outlive it); `fragment`, where set, rewrites the
// whole fragment stage (from its #version line: after the defines, before the dialect), given
// the files its source strings number.
struct ShaderInstrument {
  std::function<ShaderFiles(const ShaderFiles& base)> files;
  std::function<Result<std::string>(const std::string& text, const std::vector<std::string>& files)>
      fragment;
};

struct ProgramDesc {
  std::string shaderDir;  // root of the shader tree (shaders/, or --shader-dir)
  std::string vertex;     // file names inside shaderDir: "diffuse.vert" (or absolute paths)
  std::string fragment;
  // Set once after linking, where the program has them: uniform block -> binding point
  // (GLSL 330 and ES 3.00 have no binding qualifier) and sampler -> texture unit.
  std::vector<std::pair<std::string, GLuint>> blockBindings;
  std::vector<std::pair<std::string, int>> samplerUnits;
  std::vector<std::string> defines;  // "#define NAME 1" in both stages, after #version
  // Vertex attributes bound by name before linking; with any, the vertex stage's own
  // layout(location = N) on its inputs is dropped, so that the names decide (a foreign shader's
  // locations need not be the lab's).
  std::vector<std::pair<std::string, GLuint>> attributeLocations;
  // In order: each instrument's files over the last's, each one's fragment rewrite in turn.
  std::vector<ShaderInstrument> instruments;
};

class Program {
 public:
  Program() = default;
  // Compiles and links; the error carries the full driver log with file names and lines.
  static Result<Program> create(const ProgramDesc& desc);

  void bind() const { glUseProgram(name_.id()); }
  GLuint id() const { return name_.id(); }
  // Every file the program was built from, includes too: what a hot reload should watch.
  const std::vector<std::string>& files() const { return files_; }
  const ProgramSources& sources() const { return sources_; }

  // Location of a uniform, cached; -1 when the program has no such active uniform.
  GLint uniform(std::string_view name);
  // Its GLSL type (GL_FLOAT, GL_INT, GL_BOOL, GL_FLOAT_VEC3, ...), cached; 0 when there is none.
  GLenum uniformType(std::string_view name);
  // Set on the bound program; a name the shader does not use is ignored, as GL does.
  void set(std::string_view name, int v);
  void set(std::string_view name, float v);
  void set(std::string_view name, glm::vec2 v);
  void set(std::string_view name, glm::vec3 v);
  void set(std::string_view name, glm::vec4 v);
  void set(std::string_view name, const glm::mat3& v);
  void set(std::string_view name, const glm::mat4& v);
  void set(std::string_view name, std::span<const glm::mat4> v);  // a uniform mat4 array

 private:
  ProgramName name_;
  std::vector<std::string> files_;
  ProgramSources sources_;
  std::map<std::string, GLint, std::less<>> uniforms_;
  std::map<std::string, GLenum, std::less<>> uniformTypes_;
};

}  // namespace shadelab
