// The lower-bound programs' shaders (bench/lower_bound_shaders.h), generated per material with its
// constants written in, and the textures they sample.
#include "bench/lower_bound_shaders.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <vector>

#include <epoxy/gl.h>
#include <fmt/format.h>

#include "bench/gl_texture.h"
#include "scene/material.h"
#include "scene/scene.h"

namespace shadelab::lower_bound {

namespace {

std::string vec3Literal(glm::vec3 v) {
  return fmt::format("vec3({:.9g}, {:.9g}, {:.9g})", v.x, v.y, v.z);
}

}  // namespace

extern const char* const kVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
#ifdef CLIP
uniform vec4 clipPlane;  // the mirror's plane: what lies in front of it is not reflected
#endif
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 texcoord;
layout(location = 3) in vec4 tangent;
uniform mat4 clip, world;
uniform mat3 normalWorld;
out vec3 P, N;
out vec2 uv;
out vec4 T;
void main() {
  P = (world * vec4(position, 1.0)).xyz;
  N = normalWorld * normal;
  uv = texcoord;
  mat3 m = mat3(world);
  T = vec4(m * tangent.xyz, determinant(m) < 0.0 ? -tangent.w : tangent.w);
  gl_Position = clip * vec4(position, 1.0);
#ifdef CLIP
  gl_ClipDistance[0] = dot(clipPlane, vec4(P, 1.0));
#endif
}
)";

extern const char* const kSkyVertex = R"(#version 330 core
out vec2 ndc;
void main() {
  ndc = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(ndc, 1.0, 1.0);
}
)";

extern const char* const kSkyFragment = R"(in vec2 ndc;
uniform mat4 skyFromClip;
uniform samplerCube sky;
uniform float skyIntensity;
uniform vec3 mirrorNormal;
out vec4 color;
void main() {
  vec4 far = skyFromClip * vec4(ndc, 1.0, 1.0);
  vec3 d = normalize(far.xyz / far.w);
  color = vec4(texture(sky, d).rgb * skyIntensity, 1.0);
#ifdef REFLECTED  // seen in the mirror: times its reflectance, d.N being V.N at the mirror
  color.rgb *= MIRROR_F(dot(mirrorNormal, d));
#endif
}
)";

// A mirror material's reflectance as a GLSL function of cos = N.V (common/reflectance.glsl's).
std::string reflectanceMacro(const Material& mirror) {
  return mirror.fresnel ? fmt::format(
                              "#define MIRROR_F(c) ({0:.9g} + (1.0 - {0:.9g}) * "
                              "pow(1.0 - clamp((c), 0.0, 1.0), 5.0))\n",
                              mirror.reflectivity)
                        : fmt::format("#define MIRROR_F(c) {:.9g}\n", mirror.reflectivity);
}

// The normal map's bend of n (tangent space to world), as normalmap.frag decodes it.
std::string normalMapSource(const Material& m, int mapChannels) {
  std::string s;
  s += "  vec3 t = T.xyz - n * dot(n, T.xyz);\n  float lt = length(t);\n";
  s += "  if (lt > 1e-6) {\n    t /= lt;\n    vec3 b = (T.w < 0.0 ? -1.0 : 1.0) * cross(n, t);\n";
  s += "    vec3 bytes = texture(normalMap, uv).rgb * 255.0;\n";
  s += m.normalDecode == NormalDecode::Slide47 ? "    vec3 d = bytes / 128.0 - 1.0;\n"
                                               : "    vec3 d = bytes / 127.5 - 1.0;\n";
  if (mapChannels == 2) s += "    d.z = sqrt(max(0.0, 1.0 - dot(d.xy, d.xy)));\n";
  if (m.normalGreenDown) s += "    d.y = -d.y;\n";
  s += fmt::format("    d.xy *= {:.9g};\n    d = normalize(d);\n", m.normalStrength);
  s += "    n = normalize(d.x * t + d.y * b + d.z * n);\n  }\n";
  return s;
}

// The sky's reflection (and refraction) mixed into c, as envmap.frag does.
std::string environmentSource(const Material& m, float skySize) {
  std::string s;
  std::string F = m.fresnel ? fmt::format(
                                  "{0:.9g} + (1.0 - {0:.9g}) * pow(1.0 - clamp(dot(n, V), 0.0, "
                                  "1.0), 5.0)",
                                  m.reflectivity)
                            : fmt::format("{:.9g}", m.reflectivity);
  if (m.transmission > 0.0f)
    s += fmt::format(
        "  c = mix(c, texture(sky, refract(-V, n, {:.9g})).rgb * skyIntensity, {:.9g});\n",
        1.0f / m.ior, m.transmission);
  std::string lookup = "texture(sky, reflect(-V, n))";
  if (m.glossiness > 0.0f) {
    float width = 1.18f / std::sqrt(m.glossiness);
    float lod = std::max(0.0f, std::log2(width * skySize * 2.0f / 3.14159265f));
    lookup = fmt::format("textureLod(sky, reflect(-V, n), {:.9g})", lod);
  }
  s += fmt::format("  c = mix(c, {}.rgb * skyIntensity, {});\n", lookup, F);
  return s;
}

// The fragment shader for one material: the same equations as the framework's (docs/shading.md),
// its constants written in.
std::string fragmentSource(const Material& m, int lights, int mapChannels, float skySize,
                           Variant variant, const Material* mirror) {
  Technique t = m.technique;
  bool phongFamily = t != Technique::Diffuse;
  std::string s = "#version 330 core\n";
  s += fmt::format("#define LIGHTS {}\n", std::max(lights, 1));
  if (variant == Variant::Reflected) s += reflectanceMacro(*mirror);
  if (t == Technique::PlanarMirror) s += reflectanceMacro(m);
  s += R"(in vec3 P, N;
in vec2 uv;
in vec4 T;
uniform sampler2D albedoMap, normalMap;
uniform samplerCube sky;
uniform float skyIntensity;
uniform vec3 eye, ambient, mirrorNormal;
uniform vec3 lightPos[LIGHTS], lightColor[LIGHTS], lightSpecular[LIGHTS];
out vec4 color;
void main() {
  vec3 n = normalize(N);
)";
  if (t == Technique::NormalMap && m.normalMap >= 0) s += normalMapSource(m, mapChannels);
  s += "  if (!gl_FrontFacing) n = -n;\n";
  s += fmt::format("  vec3 albedo = texture(albedoMap, uv).rgb * {};\n", vec3Literal(m.color));
  if (!phongFamily) {  // slide 27: the first light, 1/d^2, no ambient, no highlight
    s += "  vec3 L = lightPos[0] - P;\n  float d2 = dot(L, L);\n  L *= inversesqrt(d2);\n";
    s += "  vec3 c = albedo * max(0.0, dot(L, n)) / d2 * lightColor[0];\n";
    if (variant == Variant::Reflected)
      s += "  c *= MIRROR_F(dot(mirrorNormal, normalize(eye - P)));\n";
    s += "  color = vec4(c, 1.0);\n}\n";
    return s;
  }
  s += "  vec3 V = normalize(eye - P);\n  vec3 c = ambient * albedo;\n";
  if (lights > 0) {
    s += "  for (int i = 0; i < LIGHTS; ++i) {\n";
    s += "    vec3 L = lightPos[i] - P;\n    float d = length(L);\n    L /= d;\n";
    s += "    float nl = dot(n, L);\n    if (nl <= 0.0) continue;\n";
    std::string shininess = fmt::format("{:.9g}", m.shininess);
    s += t == Technique::BlinnPhong
             ? "    float spec = pow(max(0.0, dot(n, normalize(L + V))), " + shininess + ");\n"
             : "    float spec = pow(max(0.0, dot(L, reflect(-V, n))), " + shininess + ");\n";
    s += fmt::format(
        "    c += (albedo * nl * lightColor[i] + {} * spec * lightSpecular[i]) / (d * d);\n  }}\n",
        vec3Literal(m.specular));
  }
  if (t == Technique::EnvironmentMap) s += environmentSource(m, skySize);
  if (variant == Variant::Reflected) s += "  c *= MIRROR_F(dot(mirrorNormal, V));\n";
  if (variant == Variant::MirrorOver) s += "  c *= 1.0 - MIRROR_F(dot(n, V));\n";
  s += "  color = vec4(c, 1.0);\n}\n";
  return s;
}

GLuint compile(const std::string& vertex, const std::string& fragment, std::string& log) {
  GLuint p = glCreateProgram();
  for (auto [type, text] :
       {std::pair{GL_VERTEX_SHADER, &vertex}, {GL_FRAGMENT_SHADER, &fragment}}) {
    const char* c = text->c_str();
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &c, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char buffer[2048] = {};
      glGetShaderInfoLog(s, sizeof buffer, nullptr, buffer);
      log += buffer;
    }
    glAttachShader(p, s);
    glDeleteShader(s);
  }
  glLinkProgram(p);
  GLint linked = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &linked);
  if (!linked) log += "link failed";
  return p;
}

GLuint uploadTexture(const Texture& t) {
  return uploadTexture2D(t.image, t.srgb, t.anisotropy, true);
}

GLuint uploadSky(const Environment& env) {
  GLuint id;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_CUBE_MAP, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  int levels = 0;
  for (int f = 0; f < 6; ++f) {
    ImageF level = env.faces[size_t(f)];
    for (int i = 0;; ++i) {
      for (float& v : level.pixels) v = std::clamp(v, 0.0f, 65504.0f);
      glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), i, GL_RGB16F, level.width,
                   level.height, 0, GL_RGB, GL_FLOAT, level.pixels.data());
      levels = i;
      if (level.width == 1) break;
      level = halve(level);
    }
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, levels);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  return id;
}

// Shell fur (slides 54-60) with the material's constants written in: shell i of the instanced
// draw pushed i * spacing out along the normal, with pose i / lagShells steps ago and the tips
// bent by gravity h^2; strands where the strand texture is longer than h, soft at the tips.
std::string furVertex(const Material& m) {
  const Fur& f = m.fur;
  return fmt::format(R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 texcoord;
uniform mat4 clip, pastToWorld[{}];
uniform int shellBase;
out vec3 P, N;
out vec2 uv;
flat out int shell;
void main() {{
  shell = shellBase + gl_InstanceID;
  mat4 world = pastToWorld[min(shell / {}, {})];
  float h = float(shell) / {:.9g};
  P = (world * vec4(position + float(shell) * {:.9g} * normal, 1.0)).xyz + {} * (h * h);
  N = transpose(inverse(mat3(world))) * normal;
  uv = texcoord;
  gl_Position = clip * vec4(P, 1.0);
}}
)",
                     kFurHistory, std::max(1, f.lagShells), kFurHistory - 1,
                     float(std::max(1, f.shells)), f.length / float(std::max(1, f.shells)),
                     vec3Literal(f.gravity));
}

std::string furFragment(const Material& m, int lights) {
  const Fur& f = m.fur;
  return fmt::format(R"(#version 330 core
#define LIGHTS {}
in vec3 P, N;
in vec2 uv;
flat in int shell;
uniform sampler2D albedoMap, strands;
uniform vec3 eye, ambient;
uniform vec3 lightPos[LIGHTS], lightColor[LIGHTS], lightSpecular[LIGHTS];
out vec4 color;
void main() {{
  float h = float(shell) / {:.9g};
  float alpha = 1.0;
  if (shell > 0) {{
    float strand = texture(strands, uv * {:.9g}).r;
    if (strand <= h) discard;
    alpha = clamp((strand - h) * 12.0, 0.0, 1.0);
  }}
  vec3 n = normalize(N);
  if (!gl_FrontFacing) n = -n;
  vec3 V = normalize(eye - P);
  vec3 albedo = texture(albedoMap, uv).rgb * {} * mix({:.9g}, 1.0, h);
  vec3 c = ambient * albedo;
  for (int i = 0; i < LIGHTS; ++i) {{
    vec3 L = lightPos[i] - P;
    float d = length(L);
    L /= d;
    float nl = dot(n, L);
    if (nl <= 0.0) continue;
    float spec = pow(max(0.0, dot(L, reflect(-V, n))), {:.9g});
    c += (albedo * nl * lightColor[i] + {} * spec * lightSpecular[i]) / (d * d);
  }}
  color = vec4(c, alpha);
}}
)",
                     std::max(lights, 1), float(std::max(1, f.shells)), f.strandScale,
                     vec3Literal(m.color), f.rootShade, m.shininess, vec3Literal(m.specular));
}

// Scene W's material (examples/scene-w.frag): its floor is written from docs/scene-w.md.
bool isSceneW(const Material& m) {
  const std::string& f = m.fragmentShader;
  return m.technique == Technique::Custom && f.size() >= 12 && f.ends_with("scene-w.frag");
}

namespace {

float uniformValue(const Material& m, const std::string& name, float fallback) {
  auto it = m.uniforms.find(name);
  if (it == m.uniforms.end()) return fallback;
  return std::visit(
      [](auto v) -> float {
        if constexpr (std::is_same_v<decltype(v), glm::vec3>)
          return v.x;
        else
          return float(v);
      },
      it->second);
}

}  // namespace

// Scene W as its page has it: the shading in one light, gamma 2.2 written by the shader into an
// RGBA8 target (no sRGB encoding on write).
std::string sceneWFragment(const Material& m) {
  return fmt::format(R"(#version 330 core
in vec3 P, N;
in vec2 uv;
in vec4 T;
uniform sampler2D albedoMap;
uniform vec3 eye, lightPos[1], lightColor[1];
out vec4 color;
void main() {{
  vec3 n = normalize(N);
  if (!gl_FrontFacing) n = -n;
  vec3 L = lightPos[0] - P;
  float d2 = dot(L, L);
  L *= inversesqrt(d2);
  vec3 V = normalize(eye - P);
  vec3 H = normalize(L + V);
  vec3 E = lightColor[0] / max(d2, 0.01) * max(dot(n, L), 0.0);
  vec3 albedo = texture(albedoMap, uv * {:.9g}).rgb;
  float F = {:.9g} + {:.9g} * pow(1.0 - max(dot(V, H), 0.0), 5.0);
  vec3 c = E * (albedo + F * {:.9g} * pow(max(dot(n, H), 0.0), {:.9g})) * 0.318309886;
  color = vec4(pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}}
)",
                     uniformValue(m, "uvScale", 1.0f), uniformValue(m, "F0", 0.0f),
                     1.0f - uniformValue(m, "F0", 0.0f),
                     uniformValue(m, "exponent", 1.0f) / 8.0f + 0.25f,
                     uniformValue(m, "exponent", 1.0f));
}

}  // namespace shadelab::lower_bound
