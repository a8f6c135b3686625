// The floor programs (bench/floor.h): what the cheapest hand-written GL 3.3 program does to draw
// the scene's picture. Choices, each measured on llvmpipe (docs/architecture.md, "The floor"):
// - one sRGB8 target that GL encodes on write (GL_FRAMEBUFFER_SRGB): no float target, no
//   full-screen pass; with MSAA a multisampled one resolved by a blit;
// - a shader per material, generated with the material's constants and the number of lights
//   written in as literals (no uniform blocks, no branches on features, the light loop's length
//   known to the compiler), plain uniforms for what moves (matrices, lights, eye);
// - 24-bit depth without stencil; the sky a single triangle at the far plane after the opaques;
// - the scene's own textures as it asks for them (sRGB, mipmaps, anisotropy): without
//   anisotropy the wood floor alone is FLIP 0.011 from the picture;
// - fur's shells (not its skin), with MSAA, after the resolve into the one-sample target with
//   the resolved depth, as the framework draws them (RendererDesc::furShellsAfterResolve);
// - a mirror: its pixels marked in the stencil, the mirrored world drawn there times the
//   mirror's reflectance F (written into each reflected shader), then the mirror's surface times
//   1 - F added, in an RGBA16F target that the blit resolving it encodes into sRGB8. In an sRGB8
//   target the picture was FLIP 0.0108 from the framework's (which keeps its linear target for a
//   stencil mirror and encodes in the post pass): llvmpipe's encode on write and the half-float
//   target round 11 % of the values one step apart, and FLIP counts that; the float target is
//   0.0092 from it at 1280x720, one blit dearer than sRGB8 (1.13x against 1.30x).
#include "bench/floor.h"
#include "bench/gl_texture.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <type_traits>
#include <variant>
#include <vector>

#include <epoxy/gl.h>
#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "base/color.h"
#include "scene/material.h"
#include "scene/plane.h"

namespace shadelab {

namespace {

const Material kNoMaterial{};

std::string vec3Literal(glm::vec3 v) {
  return fmt::format("vec3({:.9g}, {:.9g}, {:.9g})", v.x, v.y, v.z);
}

const char* const kVertex = R"(#version 330 core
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

const char* const kSkyVertex = R"(#version 330 core
out vec2 ndc;
void main() {
  ndc = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(ndc, 1.0, 1.0);
}
)";

const char* const kSkyFragment = R"(in vec2 ndc;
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

// What a program draws: a surface in the direct view; the same seen in the mirror (times the
// mirror's reflectance there, so that the 8-bit target holds reflection x F, not a reflection
// clipped at 1 before F dims it); the mirror's own surface over its reflection (times 1 - F,
// added) or alone (seen from behind).
enum class Variant { Direct, Reflected, MirrorOver, MirrorAlone };

// A mirror material's reflectance as a GLSL function of cos = N.V (common/reflectance.glsl's).
std::string reflectanceMacro(const Material& mirror) {
  return mirror.fresnel ? fmt::format(
                              "#define MIRROR_F(c) ({0:.9g} + (1.0 - {0:.9g}) * "
                              "pow(1.0 - clamp((c), 0.0, 1.0), 5.0))\n",
                              mirror.reflectivity)
                        : fmt::format("#define MIRROR_F(c) {:.9g}\n", mirror.reflectivity);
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
  if (t == Technique::NormalMap && m.normalMap >= 0) {
    s += "  vec3 t = T.xyz - n * dot(n, T.xyz);\n  float lt = length(t);\n";
    s += "  if (lt > 1e-6) {\n    t /= lt;\n    vec3 b = (T.w < 0.0 ? -1.0 : 1.0) * cross(n, t);\n";
    s += "    vec3 bytes = texture(normalMap, uv).rgb * 255.0;\n";
    s += m.normalDecode == NormalDecode::Slide47 ? "    vec3 d = bytes / 128.0 - 1.0;\n"
                                                 : "    vec3 d = bytes / 127.5 - 1.0;\n";
    if (mapChannels == 2) s += "    d.z = sqrt(max(0.0, 1.0 - dot(d.xy, d.xy)));\n";
    if (m.normalGreenDown) s += "    d.y = -d.y;\n";
    s += fmt::format("    d.xy *= {:.9g};\n    d = normalize(d);\n", m.normalStrength);
    s += "    n = normalize(d.x * t + d.y * b + d.z * n);\n  }\n";
  }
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
  if (t == Technique::EnvironmentMap) {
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
  }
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

// Scene W's material (examples/scene-w.frag): its floor is written from ../shared/perf/scene-w.md.
bool isSceneW(const Material& m) {
  const std::string& f = m.fragmentShader;
  return m.technique == Technique::Custom && f.size() >= 12 && f.ends_with("scene-w.frag");
}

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

}  // namespace

std::string floorUnsupported(const Scene& scene) {
  if (scene.shadows) return "it has shadows";
  if (scene.debugView != DebugView::Shaded) return "it shows a debug view";
  for (const Light& l : scene.lights)
    if (l.enabled && l.type != LightType::Point) return "a light is not a point light";
  std::string why;
  bool sceneW = false, plain = false;
  int mirrors = 0, furs = 0;
  traverse(scene.root, [&](const Node& n, const glm::mat4&) {
    if (n.mesh < 0 || !why.empty()) return;
    const Material& m = n.material >= 0 ? scene.materials[size_t(n.material)] : kNoMaterial;
    Technique t = m.technique;
    if (isSceneW(m)) {
      sceneW = true;
      return;
    }
    plain = true;
    mirrors += t == Technique::PlanarMirror;
    furs += t == Technique::Fur;
    if (t != Technique::Diffuse && t != Technique::Phong && t != Technique::BlinnPhong &&
        t != Technique::NormalMap && t != Technique::EnvironmentMap &&
        t != Technique::PlanarMirror && t != Technique::Fur)
      why = fmt::format("a material uses the '{}' technique", techniqueName(t));
    else if (m.emissive != glm::vec3(0.0f) || m.emissiveMap >= 0)
      why = "a material emits light";
    else if (!scene.meshes[size_t(n.mesh)].colors.empty())
      why = "a mesh has vertex colors";
    else if (t == Technique::EnvironmentMap && scene.environment.empty())
      why = "an environment-mapped material has no sky";
  });
  if (why.empty() && sceneW && plain) return "Scene W's shader beside other materials";
  if (why.empty() && mirrors > 1) return "it has more than one mirror";
  if (why.empty() && mirrors > 0 && furs > 0) return "it has fur and a mirror";
  if (why.empty() && mirrors == 1 && scene.mirrorMethod != MirrorMethod::Stencil)
    return "its mirror is drawn by the texture method";
  return why;
}

struct FloorProgram::State {
  struct Program {
    GLuint id = 0;
    GLint clip, world, normalWorld, eye, ambient, lightPos, lightColor, lightSpecular, clipPlane,
        mirrorNormal, pastToWorld, shellBase;
  };
  struct Draw {
    GLuint vao = 0, buffers[5] = {};
    GLsizei count = 0;
    const Node* node;
    const Material* material;
    size_t program, reflected;  // programs[]: in the direct view, in the mirror
    bool fur = false;           // drawn after the sky, blended, its shells instanced
    int shells = 1;
    bool mirror = false;  // the mirror itself: `program` over its reflection, `reflected`
                          // alone
    Plane plane;          // the mirror's, in its model space
  };
  const Scene* scene = nullptr;
  glm::ivec2 size;
  int msaa = 1;
  std::vector<Program> programs;
  std::map<std::pair<const Material*, Variant>, size_t> programOf;
  const Material* mirrorMaterial = nullptr;
  GLuint skyReflected = 0;
  GLint skyReflectedFromClip = -1, skyMirrorNormal = -1;
  std::vector<Draw> draws;
  std::vector<GLuint> textures;
  GLuint white = 0, sky = 0, skyProgram = 0, emptyVao = 0;
  GLint skyFromClip = -1;
  GLuint fbo[2] = {}, rb[3] = {}, resolved = 0;  // rb[2]: the resolve's depth, with fur
  bool furLate = false;
  bool floatTarget = false;  // a mirror: RGBA16F, encoded into sRGB8 by the resolving blit  // msaa
                             // > 1 and fur: its shells drawn after the resolve
  int lights = 0;
  bool sceneW = false;  // Scene W: RGBA8, gamma in the shader, back faces culled

  Result<void> setUp();
  void frame();
  ~State();
};

Result<void> FloorProgram::State::setUp() {
  for (const Light& l : scene->lights) lights += l.enabled;
  for (const Texture& t : scene->textures) textures.push_back(uploadTexture(t));
  // Without anisotropy: on a 1x1 texture (untextured materials) llvmpipe's anisotropic path
  // took the diffuse floor from 20 to 85 ms at 1280x720.
  Texture whiteTexture{.image = Image8::create(1, 1, 3, 255), .anisotropy = 1.0f};
  white = uploadTexture(whiteTexture);
  traverse(scene->root, [&](const Node& n, const glm::mat4&) {
    if (n.mesh >= 0 && n.material >= 0 &&
        scene->materials[size_t(n.material)].technique == Technique::PlanarMirror)
      mirrorMaterial = &scene->materials[size_t(n.material)];
  });
  float skySize = 1.0f;
  if (!scene->environment.empty()) {
    sky = uploadSky(scene->environment);
    skySize = float(scene->environment.faces[0].width);
    std::string log;
    auto skyFor = [&](bool reflected) {
      std::string head = "#version 330 core\n";
      if (reflected) head += "#define REFLECTED\n" + reflectanceMacro(*mirrorMaterial);
      GLuint p = compile(kSkyVertex, head + kSkyFragment, log);
      glUseProgram(p);
      glUniform1i(glGetUniformLocation(p, "sky"), 1);
      glUniform1f(glGetUniformLocation(p, "skyIntensity"), scene->environment.intensity);
      return p;
    };
    skyProgram = skyFor(false);
    skyFromClip = glGetUniformLocation(skyProgram, "skyFromClip");
    if (mirrorMaterial) {
      skyReflected = skyFor(true);
      skyReflectedFromClip = glGetUniformLocation(skyReflected, "skyFromClip");
      skyMirrorNormal = glGetUniformLocation(skyReflected, "mirrorNormal");
    }
    if (!log.empty()) return makeError("floor: the sky's shaders: {}", log);
    glGenVertexArrays(1, &emptyVao);
  }
  std::string failure;
  traverse(scene->root, [&](const Node& n, const glm::mat4&) {
    if (n.mesh < 0) return;
    const Material* m = n.material >= 0 ? &scene->materials[size_t(n.material)] : &kNoMaterial;
    bool isMirror = m->technique == Technique::PlanarMirror;
    auto programFor = [&](Variant variant) {
      auto key = std::pair{m, variant};
      if (auto it = programOf.find(key); it != programOf.end()) return it->second;
      int channels = m->normalMap >= 0 ? scene->textures[size_t(m->normalMap)].image.channels : 3;
      std::string log;
      sceneW = isSceneW(*m);
      bool fur = m->technique == Technique::Fur;
      std::string fragment =
          sceneW ? sceneWFragment(*m)
          : fur  ? furFragment(*m, lights)
                 : fragmentSource(*m, lights, channels, skySize, variant, mirrorMaterial);
      std::string vertex = fur ? furVertex(*m) : kVertex;
      if (variant == Variant::Reflected) vertex.insert(vertex.find('\n') + 1, "#define CLIP\n");
      Program p{.id = compile(vertex, fragment, log)};
      if (!log.empty()) failure = log;
      for (auto [location, name] : {std::pair{&p.clip, "clip"},
                                    {&p.world, "world"},
                                    {&p.normalWorld, "normalWorld"},
                                    {&p.eye, "eye"},
                                    {&p.ambient, "ambient"},
                                    {&p.lightPos, "lightPos"},
                                    {&p.lightColor, "lightColor"},
                                    {&p.lightSpecular, "lightSpecular"},
                                    {&p.clipPlane, "clipPlane"},
                                    {&p.mirrorNormal, "mirrorNormal"},
                                    {&p.pastToWorld, "pastToWorld"},
                                    {&p.shellBase, "shellBase"}})
        *location = glGetUniformLocation(p.id, name);
      glUseProgram(p.id);
      glUniform1i(glGetUniformLocation(p.id, "albedoMap"), 0);
      glUniform1i(glGetUniformLocation(p.id, "normalMap"), 2);
      glUniform1i(glGetUniformLocation(p.id, "strands"), 3);
      glUniform1i(glGetUniformLocation(p.id, "sky"), 1);
      glUniform1f(glGetUniformLocation(p.id, "skyIntensity"), scene->environment.intensity);
      programOf[key] = programs.size();
      programs.push_back(p);
      return programs.size() - 1;
    };
    size_t direct = programFor(isMirror ? Variant::MirrorOver : Variant::Direct);
    size_t reflected = isMirror         ? programFor(Variant::MirrorAlone)
                       : mirrorMaterial ? programFor(Variant::Reflected)
                                        : direct;
    const Mesh& mesh = scene->meshes[size_t(n.mesh)];
    Draw d{.node = &n,
           .material = m,
           .program = direct,
           .reflected = reflected,
           .fur = m->technique == Technique::Fur,
           .shells = std::max(1, m->fur.shells),
           .mirror = isMirror};
    if (isMirror) {
      auto plane = meshPlane(mesh);
      if (!plane) failure = plane.error().message;
      if (plane) d.plane = *plane;
    }
    glGenVertexArrays(1, &d.vao);
    glBindVertexArray(d.vao);
    glGenBuffers(5, d.buffers);
    auto attribute = [&](int i, const void* data, size_t bytes, int components) {
      glBindBuffer(GL_ARRAY_BUFFER, d.buffers[i]);
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
      glEnableVertexAttribArray(GLuint(i));
      glVertexAttribPointer(GLuint(i), components, GL_FLOAT, GL_FALSE, 0, nullptr);
    };
    attribute(0, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3), 3);
    attribute(1, mesh.normals.data(), mesh.normals.size() * sizeof(glm::vec3), 3);
    attribute(2, mesh.uvs.data(), mesh.uvs.size() * sizeof(glm::vec2), 2);
    if (m->technique == Technique::NormalMap && !mesh.tangents.empty())
      attribute(3, mesh.tangents.data(), mesh.tangents.size() * sizeof(glm::vec4), 4);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.buffers[4]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4), mesh.indices.data(),
                 GL_STATIC_DRAW);
    d.count = GLsizei(mesh.indices.size());
    glBindVertexArray(0);
    draws.push_back(d);
  });
  if (!failure.empty()) return makeError("floor: a generated shader fails: {}", failure);

  // The target: sRGB8 color (multisampled, and then a single-sampled one to resolve into) and
  // 24-bit depth.
  glGenFramebuffers(2, fbo);
  glGenRenderbuffers(3, rb);
  furLate =
      msaa > 1 && std::any_of(draws.begin(), draws.end(), [](const Draw& d) { return d.fur; });
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  auto storage = [&](GLenum format) {
    if (msaa > 1)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, msaa, format, size.x, size.y);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, format, size.x, size.y);
  };
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  GLenum colorFormat = sceneW ? GLenum(GL_RGBA8) : GLenum(GL_SRGB8_ALPHA8);
  floatTarget = mirrorMaterial != nullptr;
  storage(floatTarget ? GLenum(GL_RGBA16F) : colorFormat);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  // Stencil only for a mirror (marking its pixels).
  storage(mirrorMaterial ? GLenum(GL_DEPTH24_STENCIL8) : GLenum(GL_DEPTH_COMPONENT24));
  glFramebufferRenderbuffer(GL_FRAMEBUFFER,
                            mirrorMaterial ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                            GL_RENDERBUFFER, rb[1]);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return makeError("floor: the {}x{} target ({} samples) is incomplete", size.x, size.y, msaa);
  if (msaa > 1 || floatTarget) {
    glGenTextures(1, &resolved);
    glBindTexture(GL_TEXTURE_2D, resolved);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(colorFormat), size.x, size.y, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 nullptr);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolved, 0);
    if (furLate) {  // the shells are depth-tested against the resolved depth
      glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, size.x, size.y);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[2]);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      return makeError("floor: the {}x{} resolve target is incomplete", size.x, size.y);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return {};
}

void FloorProgram::State::frame() {
  const Camera& camera = scene->camera;
  glm::mat4 projection = camera.projection(float(size.x) / float(size.y));
  glm::mat4 view = camera.view();
  glm::mat4 viewProj = projection * view;
  std::vector<Light> exposed = exposedLights(scene->lights, scene->exposure);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  glViewport(0, 0, size.x, size.y);
  if (sceneW) {  // its page: a closed teapot, back faces culled, gamma in the shader
    glEnable(GL_CULL_FACE);
  } else {
    glEnable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_CULL_FACE);  // the teapot is open: both sides are drawn and lit
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glm::vec3 clear = scene->background;  // linear; Scene W's RGBA8 target takes it encoded
  if (sceneW) clear = {linearToSrgb(clear.x), linearToSrgb(clear.y), linearToSrgb(clear.z)};
  glClearColor(clear.x, clear.y, clear.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | (mirrorMaterial ? GL_STENCIL_BUFFER_BIT : 0));
  if (sky) {
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_CUBE_MAP, sky);
  }
  // The nodes' world matrices this frame, and the mirror's world plane.
  std::vector<glm::mat4> worlds(draws.size());
  const Draw* mirror = nullptr;
  Plane plane;
  {
    std::map<const Node*, glm::mat4> at;
    traverse(scene->root, [&](const Node& n, const glm::mat4& world) { at[&n] = world; });
    for (size_t i = 0; i < draws.size(); ++i) {
      worlds[i] = at[draws[i].node];
      if (draws[i].mirror) {
        mirror = &draws[i];
        plane = transformPlane(draws[i].plane, worlds[i]);
      }
    }
  }
  bool facing = mirror && plane.signedDistance(camera.eye) > 0.0f;
  // The eye, the ambient light and the lights (moved by `reflect`) into program p.
  auto setLights = [&](const Program& p, const glm::mat4& reflect) {
    std::vector<glm::vec3> pos, color, specular;
    for (const Light& l : exposed) {
      pos.push_back(glm::vec3(reflect * glm::vec4(l.position, 1.0f)));
      color.push_back(l.color);
      specular.push_back(l.specular);
    }
    if (pos.empty()) pos = color = specular = {glm::vec3(0.0f)};
    glUniform3fv(p.eye, 1, glm::value_ptr(camera.eye));
    glUniform3fv(p.ambient, 1, glm::value_ptr(scene->ambient));
    glUniform3fv(p.lightPos, GLsizei(pos.size()), glm::value_ptr(pos[0]));
    glUniform3fv(p.lightColor, GLsizei(pos.size()), glm::value_ptr(color[0]));
    glUniform3fv(p.lightSpecular, GLsizei(pos.size()), glm::value_ptr(specular[0]));
  };
  // Draws `which` of the nodes with world transform `reflect` * world (identity: direct).
  auto drawNodes = [&](const glm::mat4& reflect, bool reflected, auto&& which) {
    size_t bound = programs.size();
    for (size_t i = 0; i < draws.size(); ++i) {
      const Draw& d = draws[i];
      if (!which(d)) continue;
      size_t index = reflected ? d.reflected : d.program;
      const Program& p = programs[index];
      if (bound != index) {
        bound = index;
        glUseProgram(p.id);
        setLights(p, reflect);
        if (mirror) {
          glm::vec4 clipPlane = -plane.asVec4();  // keeps the mirrored world behind the mirror
          glUniform4fv(p.clipPlane, 1, glm::value_ptr(clipPlane));
          glUniform3fv(p.mirrorNormal, 1, glm::value_ptr(plane.normal));
        }
      }
      glm::mat4 world = reflect * worlds[i];
      glFrontFace(glm::determinant(glm::mat3(world)) < 0.0f ? GL_CW : GL_CCW);
      glm::mat4 clip = viewProj * world;
      glm::mat3 normalWorld = glm::transpose(glm::inverse(glm::mat3(world)));
      glUniformMatrix4fv(p.clip, 1, GL_FALSE, glm::value_ptr(clip));
      glUniformMatrix4fv(p.world, 1, GL_FALSE, glm::value_ptr(world));
      glUniformMatrix3fv(p.normalWorld, 1, GL_FALSE, glm::value_ptr(normalWorld));
      const Material& m = *d.material;
      glActiveTexture(GL_TEXTURE2);
      glBindTexture(GL_TEXTURE_2D, m.normalMap >= 0 ? textures[size_t(m.normalMap)] : white);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, m.texture >= 0 ? textures[size_t(m.texture)] : white);
      glBindVertexArray(d.vao);
      glDrawElements(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr);
    }
    glFrontFace(GL_CCW);
  };
  auto drawSky = [&](GLuint program, GLint fromClip, const glm::mat4& reflect) {
    glm::mat4 rotation = glm::mat4(glm::mat3(view * reflect));
    glm::mat4 skyFromClipMatrix = glm::inverse(projection * rotation);
    glUseProgram(program);
    glUniformMatrix4fv(fromClip, 1, GL_FALSE, glm::value_ptr(skyFromClipMatrix));
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glBindVertexArray(emptyVao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
  };
  auto isMirror = [](const Draw& d) { return d.mirror; };
  auto notMirror = [](const Draw& d) { return !d.mirror && !d.fur; };
  if (facing) {
    // The mirror's pixels marked, the mirrored world drawn in them times the mirror's F, then
    // the mirror's surface times 1 - F added over it.
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    drawNodes(glm::mat4(1.0f), false, isMirror);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glm::mat4 reflect = reflectionMatrix(plane);
    glEnable(GL_CLIP_DISTANCE0);
    drawNodes(reflect, true, notMirror);
    glDisable(GL_CLIP_DISTANCE0);
    if (sky) {
      glUseProgram(skyReflected);
      glUniform3fv(skyMirrorNormal, 1, glm::value_ptr(plane.normal));
      drawSky(skyReflected, skyReflectedFromClip, reflect);
    }
    glDisable(GL_STENCIL_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    drawNodes(glm::mat4(1.0f), false, isMirror);
    glDisable(GL_BLEND);
  } else if (mirror) {
    drawNodes(glm::mat4(1.0f), true, isMirror);  // seen from behind: its surface alone
  }
  drawNodes(glm::mat4(1.0f), false, notMirror);
  if (sky) drawSky(skyProgram, skyFromClip, glm::mat4(1.0f));  // where nothing was drawn
  // Fur last, over the sky: the skin both sides, then the shells facing the eye, blended; with
  // MSAA the shells after the resolve, at one sample per pixel.
  auto drawFur = [&](bool skin, bool shells) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (size_t i = 0; i < draws.size(); ++i) {
      const Draw& d = draws[i];
      if (!d.fur) continue;
      const Program& p = programs[d.program];
      glUseProgram(p.id);
      setLights(p, glm::mat4(1.0f));
      glUniformMatrix4fv(p.clip, 1, GL_FALSE, glm::value_ptr(viewProj));
      std::array<glm::mat4, kFurHistory> past;
      auto it = scene->pastWorlds.find(d.node->name);
      bool known = it != scene->pastWorlds.end() && !it->second.empty();
      for (size_t k = 0; k < past.size(); ++k)
        past[k] = known ? it->second[std::min(k, it->second.size() - 1)] : worlds[i];
      glUniformMatrix4fv(p.pastToWorld, kFurHistory, GL_FALSE, glm::value_ptr(past[0]));
      glFrontFace(glm::determinant(glm::mat3(past[0])) < 0.0f ? GL_CW : GL_CCW);
      const Material& m = *d.material;
      glActiveTexture(GL_TEXTURE3);
      glBindTexture(GL_TEXTURE_2D, m.fur.strands >= 0 ? textures[size_t(m.fur.strands)] : white);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, m.texture >= 0 ? textures[size_t(m.texture)] : white);
      glBindVertexArray(d.vao);
      if (skin) {
        glUniform1i(p.shellBase, 0);
        glDrawElementsInstanced(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr, 1);
      }
      if (shells && d.shells > 1) {
        glEnable(GL_CULL_FACE);
        glUniform1i(p.shellBase, 1);
        glDrawElementsInstanced(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr, d.shells - 1);
        if (!sceneW) glDisable(GL_CULL_FACE);
      }
      glFrontFace(GL_CCW);
    }
    glDisable(GL_BLEND);
  };
  drawFur(true, !furLate);
  if (msaa > 1 || floatTarget) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
    glBlitFramebuffer(0, 0, size.x, size.y, 0, 0, size.x, size.y,
                      GL_COLOR_BUFFER_BIT | (furLate ? GL_DEPTH_BUFFER_BIT : 0u), GL_NEAREST);
  }
  if (furLate) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
    drawFur(false, true);
  }
  glDisable(GL_FRAMEBUFFER_SRGB);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

FloorProgram::State::~State() {
  glBindVertexArray(0);
  for (Draw& d : draws) {
    glDeleteVertexArrays(1, &d.vao);
    glDeleteBuffers(5, d.buffers);
  }
  for (const Program& p : programs) glDeleteProgram(p.id);
  glDeleteTextures(GLsizei(textures.size()), textures.data());
  glDeleteTextures(1, &white);
  if (sky) glDeleteTextures(1, &sky);
  if (skyProgram) glDeleteProgram(skyProgram);
  if (skyReflected) glDeleteProgram(skyReflected);
  if (emptyVao) glDeleteVertexArrays(1, &emptyVao);
  glDeleteFramebuffers(2, fbo);
  glDeleteRenderbuffers(3, rb);
  if (resolved) glDeleteTextures(1, &resolved);
}

Result<std::unique_ptr<FloorProgram>> FloorProgram::create(const Scene& scene, glm::ivec2 size,
                                                           int msaa) {
  if (std::string why = floorUnsupported(scene); !why.empty())
    return makeError("the floor program cannot draw this scene: {}", why);
  std::unique_ptr<FloorProgram> f(new FloorProgram);
  f->state_ = std::make_unique<State>();
  f->state_->scene = &scene;
  f->state_->size = size;
  f->state_->msaa = std::max(1, msaa);
  if (auto ok = f->state_->setUp(); !ok) return ok.error();
  return f;
}

FloorProgram::~FloorProgram() = default;

void FloorProgram::frame() {
  state_->frame();
}

Image8 FloorProgram::readback() const {
  glm::ivec2 size = state_->size;
  Image8 rgba = Image8::create(size.x, size.y, 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER,
                    state_->fbo[state_->msaa > 1 || state_->floatTarget ? 1 : 0]);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, rgba.pixels.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  flipVertical(rgba);
  return convertChannels(rgba, 3);
}

std::string FloorProgram::describe() {
  return "sRGB8 target (GL_FRAMEBUFFER_SRGB, MSAA resolved by a blit; with a mirror RGBA16F "
         "encoded by that blit), 24-bit depth, a shader per material with its constants and "
         "light count as literals, sky last, fur's shells after the resolve, a mirror's "
         "reflection times F in its shaders";
}

}  // namespace shadelab
