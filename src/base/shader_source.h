// GLSL source assembly: `#include "file"` with `#line` so errors name the right file and line.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "base/error.h"

namespace shadelab {

inline constexpr const char* kGlslVersion = "#version 330 core";

enum class ShaderStage { Vertex, Fragment };

struct ShaderSource {
  std::string text;                // ready for glShaderSource
  std::vector<std::string> files;  // files[i] is source-string number i in #line and in logs
  // The main file's own #version (300 for "300 es"), 0 where it has none. The text always starts
  // "#version 330 core"; an older or unversioned file needs stagePrelude's definitions too.
  int version = 330;
};

// Where the preprocessor reads files from: the disk, or (for tests and the fuzzer) memory.
struct ShaderFiles {
  std::function<bool(const std::string& path)> exists;
  std::function<Result<std::string>(const std::string& path)> read;
  std::function<std::string(const std::string& path)> identity;  // one name per file
};
const ShaderFiles& diskShaderFiles();
// Files held in memory, by path ("dir/name"); `files` must outlive the result.
ShaderFiles memoryShaderFiles(const std::map<std::string, std::string>& files);

// Limits on what one shader may pull in.
inline constexpr int kMaxIncludeDepth = 16;
inline constexpr size_t kMaxShaderFileBytes = size_t(1) << 20;
inline constexpr size_t kMaxShaderSourceBytes = size_t(4) << 20;  // all files together

// Loads `dir/file` — which starts with `#version 330 core` (or 330, 300 es, 100 to 150, or has
// no version line: it becomes 330 core) — and splices in every
// `#include "name"` (relative to the including file, then to the main file's folder, then to
// `dir`; each file once, at most
// kMaxIncludeDepth deep, each file and the whole within the byte limits above).
Result<ShaderSource> loadShaderSource(const std::string& dir, const std::string& file,
                                      const ShaderFiles& files = diskShaderFiles());

// What a source older than GLSL 3.30 (or without a version line) needs to compile as 3.30 core,
// for `stage`, to go after the #version line: `attribute` and `varying` as `in`/`out`,
// texture2D/textureCube and their Lod/Proj forms as texture/textureLod/textureProj, and
// gl_FragColor (or gl_FragData) as an output of the fragment stage where the code writes it.
// Empty for GLSL 3.30 and 3.00 ES sources.
std::string stagePrelude(const ShaderSource& source, ShaderStage stage);
// A Shadertoy shader: it defines mainImage(out vec4, in vec2) and no main(). stagePrelude then
// declares Shadertoy's inputs (iResolution, iTime, iTimeDelta, iFrameRate, iFrame, iChannelTime,
// iChannelResolution, iMouse, iDate, iSampleRate, iChannel0-3) and stageEpilogue (to go after
// the file) writes the main() that calls mainImage with gl_FragCoord.xy.
bool isShadertoy(const ShaderSource& source);
std::string stageEpilogue(const ShaderSource& source, ShaderStage stage);
// Whether the code (not its comments) calls .length(): on a vector that takes GLSL 4.20 (or
// ARB_shading_language_420pack), where it is the component count.
bool usesLengthMethod(const ShaderSource& source);
// Whether the code calls GLSL ES 3.00's packHalf2x16 and its kin, which desktop GLSL has from
// 4.20 (or ARB_shading_language_packing).
bool usesPacking(const ShaderSource& source);

// The GLSL a driver takes. Shader files are desktop GLSL 3.30 core; for GLSL ES 3.00 (WebGL2,
// OpenGL ES 3.0) toDialect rewrites an assembled source: `#version 300 es`, precision for every
// type ES leaves without a default, SHADELAB_GLSL_ES defined. ES has no gl_ClipDistance: with
// `clipDistanceExtension` (WEBGL_clip_cull_distance) it is enabled by its #extension; without,
// the vertex stage's gl_ClipDistance[0] becomes an output and the fragment stage discards where
// it is negative (main is wrapped in both stages so that any pair of shaders still links).
struct GlslDialect {
  bool es = false;
  bool clipDistanceExtension = false;
};
std::string toDialect(const std::string& source, ShaderStage stage, const GlslDialect& dialect);

// Rewrites a driver's compile log so that each "0:12(5): error: ..." (Mesa), "0(12) : error ..."
// (NVIDIA) or "ERROR: 0:12: ..." (AMD, Intel) names the file: "dir/x.frag:12: error: ...".
std::string translateShaderLog(const std::string& log, const std::vector<std::string>& files);

// A fragment stage instrumented to find endless loops (`grade`: llvmpipe ends a loop at its
// cap, a GPU hangs): every `for` and `while` (and `do ... while`) condition first counts the
// invocation's iterations, and past `limit` of them the loop ends; main() becomes a function that
// a new main() calls, then discards the fragment unless the count was passed. A samples-passed
// query over a draw thus counts the pixels that looped `limit` times. `text`: a whole stage's
// source, from its #version line.
std::string guardLoops(const std::string& text, int limit);
// The define ("SHADELAB_LOOP_GUARD N") that asks a program's compile for guardLoops.
inline constexpr const char* kLoopGuardDefine = "SHADELAB_LOOP_GUARD";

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

}  // namespace shadelab
