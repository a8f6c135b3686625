// The dialect translation (base/shader_dialect.h): stage preludes and epilogues, GLSL ES 3.00.
#include "base/shader_dialect.h"

#include <regex>
#include <utility>

#include <fmt/format.h>

#include "base/glsl_text.h"

namespace shadelab {

bool isShadertoy(const ShaderSource& source) {
  static const std::regex mainDefined(R"(\bvoid\s+main\s*\()");
  std::string code = withoutComments(source.text);
  return (hasWord(code, "mainImage") || hasWord(code, "mainCubemap")) &&
         !std::regex_search(code, mainDefined);
}

// Shadertoy's main() for a cube-map pass (its pass.js): each face drawn with the ray from the
// cube's centre through the face's pixel, the corners of face f (GL's order) at
// shadelab_cubeCorners[4f..4f+3] — bottom left, bottom right, top right, top left of the
// drawn face.
static std::string cubemapMain() {
  return "uniform int shadelab_cubeFace;\n"
         "const vec3 shadelab_cubeCorners[24] = vec3[24](\n"
         "  vec3(1, 1, 1), vec3(1, 1, -1), vec3(1, -1, -1), vec3(1, -1, 1),\n"
         "  vec3(-1, 1, -1), vec3(-1, 1, 1), vec3(-1, -1, 1), vec3(-1, -1, -1),\n"
         "  vec3(-1, 1, -1), vec3(1, 1, -1), vec3(1, 1, 1), vec3(-1, 1, 1),\n"
         "  vec3(-1, -1, 1), vec3(1, -1, 1), vec3(1, -1, -1), vec3(-1, -1, -1),\n"
         "  vec3(-1, 1, 1), vec3(1, 1, 1), vec3(1, -1, 1), vec3(-1, -1, 1),\n"
         "  vec3(1, 1, -1), vec3(-1, 1, -1), vec3(-1, -1, -1), vec3(1, -1, -1));\n"
         "void main() {\n  vec4 color = vec4(0.0, 0.0, 0.0, 1.0);\n"
         "  int f = 4 * shadelab_cubeFace;\n  vec2 st = gl_FragCoord.xy / iResolution.xy;\n"
         "  vec3 rd = normalize(mix(mix(shadelab_cubeCorners[f], shadelab_cubeCorners[f + 1], "
         "st.x),\n    mix(shadelab_cubeCorners[f + 3], shadelab_cubeCorners[f + 2], st.x), "
         "st.y));\n"
         "  mainCubemap(color, gl_FragCoord.xy, vec3(0.0), rd);\n  shadelab_fragColor = "
         "color;\n}\n";
}

std::string stageEpilogue(const ShaderSource& source, ShaderStage stage) {
  if (stage != ShaderStage::Fragment || !isShadertoy(source)) return {};
  std::string code = withoutComments(source.text);
  // A golfer's `#define mainImage(o, u) ...` is not this call's.
  std::string image =
      "void main() {\n  vec4 color = vec4(0.0, 0.0, 0.0, 1.0);\n"
      "  mainImage(color, gl_FragCoord.xy);\n  shadelab_fragColor = color;\n}\n";
  if (!hasWord(code, "mainCubemap")) return "\n#undef mainImage\n" + image;
  if (!hasWord(code, "mainImage")) return "\n#undef mainCubemap\n" + cubemapMain();
  // Both: the cube-map pass's (SHADELAB_CUBE_PASS) or the picture's.
  return "\n#undef mainImage\n#undef mainCubemap\n#ifdef SHADELAB_CUBE_PASS\n" + cubemapMain() +
         "#else\n" + image + "#endif\n";
}

bool usesLengthMethod(const ShaderSource& source) {
  return withoutComments(source.text).find(".length()") != std::string::npos;
}

bool usesPacking(const ShaderSource& source) {
  static const std::regex packing(R"(\b(un)?pack(Snorm|Unorm|Half)2x16\s*\()");
  return std::regex_search(withoutComments(source.text), packing);
}

// iChannel0-3: each a sampler2D, a samplerCube where the pass defines SHADELAB_CHANNELn_CUBE (a
// cube-map input) or a sampler3D where it defines SHADELAB_CHANNELn_3D (a volume): Shadertoy
// declares each channel as its input's type.
static std::string shadertoyChannels() {
  std::string out;
  for (int n = 0; n < 4; ++n)
    out += fmt::format(
        "#if defined(SHADELAB_CHANNEL{0}_CUBE)\nuniform samplerCube iChannel{0};\n"
        "#elif defined(SHADELAB_CHANNEL{0}_3D)\nuniform highp sampler3D iChannel{0};\n#else\n"
        "uniform sampler2D iChannel{0};\n#endif\n",
        n);
  return out;
}

std::string stagePrelude(const ShaderSource& source, ShaderStage stage, bool three) {
  bool vertex = stage == ShaderStage::Vertex;
  std::string out = threePrelude(withoutComments(source.text), stage, three);
  // Shadertoy's inputs, as it declares them for a shader (its "Shader Inputs").
  if (!vertex && isShadertoy(source))
    out +=
        "uniform vec3 iResolution;\nuniform float iTime;\nuniform float iTimeDelta;\n"
        "uniform float iFrameRate;\nuniform int iFrame;\nuniform float iChannelTime[4];\n"
        "uniform vec3 iChannelResolution[4];\nuniform vec4 iMouse;\nuniform vec4 iDate;\n"
        "uniform float iSampleRate;\n" +
        shadertoyChannels() + "out vec4 shadelab_fragColor;\n";
  if (source.version >= 330 || source.version == 300) return out;
  std::string code = withoutComments(source.text);
  if (hasWord(code, "attribute") && vertex) out += "#define attribute in\n";
  if (hasWord(code, "varying")) out += vertex ? "#define varying out\n" : "#define varying in\n";
  const std::pair<const char*, const char*> renamed[] = {{"texture2D", "texture"},
                                                         {"texture2DProj", "textureProj"},
                                                         {"texture2DLod", "textureLod"},
                                                         {"texture2DProjLod", "textureProjLod"},
                                                         {"textureCube", "texture"},
                                                         {"textureCubeLod", "textureLod"},
                                                         {"texture2DLodEXT", "textureLod"},
                                                         {"textureCubeLodEXT", "textureLod"},
                                                         {"texture2DGradEXT", "textureGrad"},
                                                         {"gl_FragDepthEXT", "gl_FragDepth"}};
  for (auto [from, to] : renamed)
    if (hasWord(code, from)) out += fmt::format("#define {} {}\n", from, to);
  if (!vertex && hasWord(code, "gl_FragColor"))
    out += "out vec4 shadelab_FragColor;\n#define gl_FragColor shadelab_FragColor\n";
  else if (!vertex && hasWord(code, "gl_FragData"))
    out += "out vec4 shadelab_FragData[1];\n#define gl_FragData shadelab_FragData\n";
  return out;
}

namespace {

// Whether `code` declares `name` anywhere — a uniform, an input, a block's member, a variable:
// a type before it, and a ';', '[', ',', '=' or ')' after (or the lab's SHADELAB_INIT: abi.h).
bool declares(const std::string& code, const std::string& name) {
  std::regex declared("\\b(\\w+)\\s+" + name + "\\s*([;\\[,=)]|SHADELAB_INIT)");
  for (std::sregex_iterator it(code.begin(), code.end(), declared), end; it != end; ++it)
    if ((*it)[1] != "return" && (*it)[1] != "else") return true;
  return false;
}

}  // namespace

std::string threePrelude(const std::string& code, ShaderStage stage, bool force) {
  bool vertex = stage == ShaderStage::Vertex;
  // The names only three.js gives: one used and not declared is its prefix's.
  static const char* const kUniforms[] = {"modelMatrix",   "modelViewMatrix", "projectionMatrix",
                                          "viewMatrix",    "normalMatrix",    "cameraPosition",
                                          "isOrthographic"};
  bool three = force;
  for (const char* name : kUniforms)
    three = three || (hasWord(code, name) && !declares(code, name));
  if (!three) return {};
  const std::pair<const char*, const char*> vertexNames[] = {
      {"mat4", "modelMatrix"},   {"mat4", "modelViewMatrix"}, {"mat4", "projectionMatrix"},
      {"mat4", "viewMatrix"},    {"mat3", "normalMatrix"},    {"vec3", "cameraPosition"},
      {"bool", "isOrthographic"}};
  const std::pair<const char*, const char*> fragmentNames[] = {
      {"mat4", "viewMatrix"}, {"vec3", "cameraPosition"}, {"bool", "isOrthographic"}};
  std::string out = "#define SHADER_TYPE ShaderMaterial\n";
  auto declare = [&](const char* qualifier, const char* type, const char* name) {
    if (!declares(code, name)) out += fmt::format("{} {} {};\n", qualifier, type, name);
  };
  if (vertex) {
    for (auto [type, name] : vertexNames) declare("uniform", type, name);
    for (auto [type, name] : {std::pair{"vec3", "position"}, {"vec3", "normal"}, {"vec2", "uv"}})
      declare("in", type, name);
    if (!declares(code, "color"))
      out +=
          "#if defined(USE_COLOR_ALPHA)\nin vec4 color;\n#elif defined(USE_COLOR)\n"
          "in vec3 color;\n#endif\n";
    if (!declares(code, "tangent")) out += "#ifdef USE_TANGENT\nin vec4 tangent;\n#endif\n";
  } else {
    for (auto [type, name] : fragmentNames) declare("uniform", type, name);
    static const std::regex defined(R"(\bvec4\s+linearToOutputTexel\s*\()");
    if (!std::regex_search(code, defined))
      out += "vec4 linearToOutputTexel(vec4 value) { return value; }\n";
  }
  return out;
}

std::string toDialect(const std::string& source, ShaderStage stage, const GlslDialect& dialect) {
  if (!dialect.es) return source;
  size_t firstLine = source.find('\n'), header = sourceHeaderEnd(source);
  std::string body = source.substr(header);
  // The file's own #extension lines stay first, before anything the lab declares.
  std::string prelude = "#version 300 es\n";
  if (firstLine != std::string::npos && firstLine < header)
    prelude += source.substr(firstLine + 1, header - firstLine - 1);
  if (dialect.clipDistanceExtension)
    prelude += "#extension GL_ANGLE_clip_cull_distance : require\n";
  // ES gives float and int no default in the fragment stage, nor these samplers in any.
  prelude +=
      "precision highp float;\nprecision highp int;\nprecision highp sampler2D;\n"
      "precision highp samplerCube;\nprecision highp sampler2DArray;\n"
      "precision highp sampler2DShadow;\nprecision highp sampler2DArrayShadow;\n"
      "precision highp sampler3D;\n#define SHADELAB_GLSL_ES 1\n";
  if (dialect.clipDistanceExtension) return prelude + body;
  // gl_ClipDistance[0] by hand: an output written before main's own code runs, and a discard.
  bool vertex = stage == ShaderStage::Vertex;
  prelude += vertex ? "out float shadelab_clipDistance;\n" : "in float shadelab_clipDistance;\n";
  body = replaceWord(body, "gl_ClipDistance[0]", "shadelab_clipDistance");
  body = replaceWord(body, "main", "shadelab_main");
  body +=
      vertex
          ? "void main() {\n  shadelab_clipDistance = 1.0;\n  shadelab_main();\n}\n"
          : "void main() {\n  if (shadelab_clipDistance < 0.0) discard;\n  shadelab_main();\n}\n";
  return prelude + body;
}

}  // namespace shadelab
