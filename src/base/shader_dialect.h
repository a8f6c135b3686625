// The dialect translation of an assembled shader source (base/shader_source.h): what an older
// GLSL or Shadertoy's file needs to compile as 3.30 core (the stage prelude and epilogue), the
// extensions a lecture's code relies on, and the GLSL ES 3.00 rewrite for WebGL2.
#pragma once

#include <string>

#include "base/shader_source.h"

namespace shadelab {

// What a source older than GLSL 3.30 (or without a version line) needs to compile as 3.30 core,
// for `stage`, to go after the #version line: `attribute` and `varying` as `in`/`out`,
// texture2D/textureCube and their Lod/Proj forms as texture/textureLod/textureProj, and
// gl_FragColor (or gl_FragData) as an output of the fragment stage where the code writes it.
// Empty for GLSL 3.30 and 3.00 ES sources.
// `three`: the declarations three.js's WebGLProgram prepends to a ShaderMaterial's stage
// (threePrelude) whatever the code uses; without it they are given where the code uses three.js's
// names (projectionMatrix, modelViewMatrix, ...) and does not declare them.
std::string stagePrelude(const ShaderSource& source, ShaderStage stage, bool three = false);
// The define a material's "dialect": "three" puts on its programs (compile() reads it).
inline constexpr const char* kThreeDialectDefine = "SHADELAB_DIALECT_THREE";
// three.js's ShaderMaterial prefix (WebGLProgram): the matrices, cameraPosition, isOrthographic,
// and in the vertex stage the attributes position, normal, uv (color with USE_COLOR, a vec4 with
// USE_COLOR_ALPHA; tangent with USE_TANGENT); each only where the code does not declare it. The
// fragment stage's linearToOutputTexel is the identity: the lab encodes the picture itself.
// Empty where the code is not three.js's (and `force` is off).
std::string threePrelude(const std::string& code, ShaderStage stage, bool force);
// A Shadertoy shader: it defines mainImage(out vec4, in vec2) or mainCubemap(out vec4, in vec2,
// in vec3, in vec3), and no main(). stagePrelude then declares Shadertoy's inputs (iResolution,
// iTime, iTimeDelta, iFrameRate, iFrame, iChannelTime, iChannelResolution, iMouse, iDate,
// iSampleRate, iChannel0-3) and stageEpilogue (to go after the file) writes the main() that
// calls mainImage with gl_FragCoord.xy, or mainCubemap with the ray through the pixel of the
// face shadelab_cubeFace (0 to 5, set by the pass) as Shadertoy's Cube A does.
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

}  // namespace shadelab
