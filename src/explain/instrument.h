// The shader-text instrumentation the explain tools need (docs/explain.md): the loop guard that
// finds endless loops, and the watch that makes a fragment write an expression's value. Each
// comes as a ShaderInstrument (gpu/program.h) for a program's, or a renderer's, compile.
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "base/shader_source.h"
#include "gpu/program.h"

namespace shadelab {

// A fragment stage instrumented to find endless loops (`grade`: llvmpipe ends a loop at its
// cap, a GPU hangs): every `for` and `while` (and `do ... while`) condition first counts the
// invocation's iterations, and past `limit` of them the loop ends; main() becomes a function that
// a new main() calls, then discards the fragment unless the count was passed. A samples-passed
// query over a draw thus counts the pixels that looped `limit` times. `text`: a whole stage's
// source, from its #version line.
std::string guardLoops(const std::string& text, int limit);

// `--watch FILE:LINE:EXPR`: the value of a GLSL expression at a line of a shader, computed by
// the driver from an instrumented copy of the program (docs/explain.md).
struct ShaderWatch {
  std::string file;        // as given; matched by the file it names (links followed)
  int line = 0;            // 1-based: the value after that line has run
  std::string expression;  // float, int, bool, vec2-4 or ivec2-4
  // What the fragment writes: 0 the value (x, y, z, w; unused components 0), 1 the number of
  // its components in x (0 where the line did not run for that fragment).
  int pass = 0;
  bool operator==(const ShaderWatch&) const = default;
};
// "FILE:LINE:EXPR" -> the watch; the expression may itself hold colons.
Result<ShaderWatch> parseShaderWatch(const std::string& text);
// The files with the watched one read as it is, but for the expression recorded at the end of
// its line (before a // comment there). `base` must outlive the result.
ShaderFiles watchedShaderFiles(const ShaderFiles& base, const ShaderWatch& watch);
// Whether the program's files include the watched one.
bool watches(const ShaderWatch& watch, const std::vector<std::string>& files);
// A whole fragment stage (from its #version line) whose files hold the watch, made to write
// the watched value (or its component count, by watch.pass) instead of its color: the recording
// functions after the #version and #extension lines, main() wrapped. Fails where no vec4 output
// (nor gl_FragColor) is declared.
Result<std::string> wrapWatchedMain(const std::string& text, const ShaderWatch& watch);

// What makes every program's fragment stage guardLoops(text, limit).
ShaderInstrument loopGuardInstrument(int limit);
// What makes the program whose fragment stage includes the watched file write the watched
// value (or its component count, by watch.pass) in place of its color.
ShaderInstrument watchInstrument(const ShaderWatch& watch);

}  // namespace shadelab
