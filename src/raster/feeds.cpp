// Feeds: system values by name, the dialects' names, resolution against a linked program's
// active uniforms, and setting them per draw.
#include "raster/feeds.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "base/number.h"

namespace shadelab {

namespace {

using Shape = FeedShape;

bool isSampler(GLenum type) {
  return type == GL_SAMPLER_2D;
}

// Whether a uniform of GL type `type` can be given a value of this shape.
bool fits(Shape shape, GLenum type) {
  switch (shape) {
    case Shape::Mat4:
    case Shape::Mat3:
      return type == GL_FLOAT_MAT4 || type == GL_FLOAT_MAT3;
    case Shape::Vec3:
    case Shape::Vec4:
    case Shape::Vec2:
      return type == GL_FLOAT_VEC2 || type == GL_FLOAT_VEC3 || type == GL_FLOAT_VEC4;
    case Shape::Float:
    case Shape::Int:
      return type == GL_FLOAT || type == GL_INT || type == GL_BOOL || type == GL_UNSIGNED_INT;
    case Shape::Sampler:
      return isSampler(type);
  }
  return false;
}

std::string glTypeName(GLenum type) {
  switch (type) {
    case GL_FLOAT:
      return "float";
    case GL_FLOAT_VEC2:
      return "vec2";
    case GL_FLOAT_VEC3:
      return "vec3";
    case GL_FLOAT_VEC4:
      return "vec4";
    case GL_INT:
      return "int";
    case GL_UNSIGNED_INT:
      return "uint";
    case GL_BOOL:
      return "bool";
    case GL_FLOAT_MAT3:
      return "mat3";
    case GL_FLOAT_MAT4:
      return "mat4";
    case GL_SAMPLER_2D:
      return "sampler2D";
    case GL_SAMPLER_CUBE:
      return "samplerCube";
    default:
      return fmt::format("type 0x{:x}", type);
  }
}

// A dialect's names: the uniform (a pattern with [] for each light where it has one) and what
// feeds it; "a|b" takes the first alternative the uniform's type fits.
struct DialectName {
  const char* uniform;
  const char* feed;
};
struct Dialect {
  const char* name;
  std::vector<DialectName> names;
};

// glslViewer's frame inputs (UNIFORMS.md), a surface's and a screen pass's alike, and `more`.
std::vector<DialectName> glslViewerFrame(std::vector<DialectName> more) {
  std::vector<DialectName> names = {
      {"u_time", "time"}, {"u_delta", "timeDelta"},       {"u_frame", "frame"},
      {"u_date", "date"}, {"u_resolution", "resolution"}, {"u_mouse", "mouse"}};
  names.insert(names.end(), more.begin(), more.end());
  return names;
}

const std::vector<Dialect>& dialects() {
  static const std::vector<Dialect> d = {
      {"lecture",
       {{"transform", "transform"},
        {"toWorld", "toWorld"},
        {"normalToWorld", "normalToWorld"},
        {"lightPos", "light0.position"},
        {"lightColor", "light0.color"}}},
      // LearnOpenGL's lighting chapters: its structs with the constants that make its
      // attenuation the lab's 1/d^2 (constant 0, linear 0, quadratic 1).
      {"LearnOpenGL",
       {{"model", "toWorld"},
        {"view", "view"},
        {"projection", "projection"},
        {"viewPos", "camera.eye"},
        {"objectColor", "material.color"},
        {"material.ambient", "material.color"},
        {"material.diffuse", "texture|material.color"},
        {"material.specular", "white|material.specular"},
        {"material.shininess", "material.shininess"},
        {"texture_diffuse1", "texture"},
        {"texture_specular1", "white"},
        {"texture_normal1", "normal_map"},
        {"light.position", "light0.position"},
        {"light.direction", "light0.direction"},
        {"light.ambient", "ambient"},
        {"light.diffuse", "light0.color"},
        {"light.specular", "light0.specular"},
        {"light.color", "light0.color"},
        {"light.constant", "0"},
        {"light.linear", "0"},
        {"light.quadratic", "1"},
        {"light.cutOff", "light0.cos_inner"},
        {"light.outerCutOff", "light0.cos_outer"},
        {"pointLights[].position", "lights[].position"},
        {"pointLights[].ambient", "ambient"},
        {"pointLights[].diffuse", "lights[].color"},
        {"pointLights[].specular", "lights[].specular"},
        {"pointLights[].constant", "0"},
        {"pointLights[].linear", "0"},
        {"pointLights[].quadratic", "1"},
        {"dirLight.direction", "light0.direction"},
        {"dirLight.ambient", "ambient"},
        {"dirLight.diffuse", "light0.color"},
        {"dirLight.specular", "light0.specular"},
        {"spotLight.position", "light0.position"},
        {"spotLight.direction", "light0.direction"},
        {"spotLight.cutOff", "light0.cos_inner"},
        {"spotLight.outerCutOff", "light0.cos_outer"},
        {"spotLight.ambient", "ambient"},
        {"spotLight.diffuse", "light0.color"},
        {"spotLight.specular", "light0.specular"},
        {"spotLight.constant", "0"},
        {"spotLight.linear", "0"},
        {"spotLight.quadratic", "1"}}},
      // glslViewer's UNIFORMS.md.
      {"glslViewer", glslViewerFrame({{"u_camera", "camera.eye"},
                                      {"u_cameraDistance", "camera.distance"},
                                      {"u_cameraNearClip", "camera.near"},
                                      {"u_cameraFarClip", "camera.far"},
                                      {"u_normalMatrix", "normalMatrix"},
                                      {"u_modelMatrix", "toWorld"},
                                      {"u_viewMatrix", "view"},
                                      {"u_projectionMatrix", "projection"},
                                      {"u_modelViewProjectionMatrix", "transform"},
                                      {"u_light", "light0.position"},
                                      {"u_lightColor", "light0.color"},
                                      {"u_tex0", "texture"}})},
  };
  return d;
}

// A screen pass's: Shadertoy's inputs, and glslViewer's with its textures as the channels.
const std::vector<Dialect>& screenDialects() {
  static const std::vector<Dialect> d = {
      {"Shadertoy",
       {{"iResolution", "resolution"},
        {"iTime", "time"},
        {"iTimeDelta", "timeDelta"},
        {"iFrameRate", "frameRate"},
        {"iFrame", "frame"},
        {"iMouse", "mouse"},
        {"iDate", "date"},
        {"iSampleRate", "sampleRate"},
        {"iChannel0", "channel0"},
        {"iChannel1", "channel1"},
        {"iChannel2", "channel2"},
        {"iChannel3", "channel3"},
        {"iChannelResolution[]", "channels[].resolution"},
        {"iChannelTime[]", "time"}}},
      {"glslViewer", glslViewerFrame({{"u_tex0", "channel0"},
                                      {"u_tex1", "channel1"},
                                      {"u_tex2", "channel2"},
                                      {"u_tex3", "channel3"},
                                      {"u_tex0Resolution", "channel0.resolution"},
                                      {"u_tex1Resolution", "channel1.resolution"},
                                      {"u_tex2Resolution", "channel2.resolution"},
                                      {"u_tex3Resolution", "channel3.resolution"}})},
  };
  return d;
}

// "lights[3].Position" -> "lights[].Position" and 3 (the first index); no index: -1.
std::pair<std::string, int> pattern(const std::string& name) {
  std::string out;
  int index = -1;
  for (size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '[') {
      size_t close = name.find(']', i);
      if (close == std::string::npos) break;
      if (index < 0) index = std::atoi(name.c_str() + i + 1);
      out += "[]";
      i = close;
    } else {
      out += name[i];
    }
  }
  return {out, index};
}

// Where `base` (a uniform's or attribute's name up to its first . or [) is declared: "file:line",
// from the assembled sources' #line directives; "" if it is not found.
std::string declaration(const ProgramSources& sources, const std::string& keyword,
                        const std::string& base) {
  std::regex decl("\\b" + keyword + "\\b[^;]*\\b" + base + "\\b");
  for (size_t s = 0; s < sources.texts.size(); ++s) {
    std::istringstream in(sources.texts[s]);
    int line = 0, file = 0;
    for (std::string text; std::getline(in, text); ++line) {
      int n = 0, f = 0;
      if (std::sscanf(text.c_str(), "#line %d %d", &n, &f) == 2) {
        line = n - 1, file = f;
        continue;
      }
      if (std::regex_search(text, decl) && size_t(file) < sources.files[s].size())
        return fmt::format("{}:{}", sources.files[s][size_t(file)], line);
    }
  }
  return "";
}

std::string baseName(const std::string& name) {
  return name.substr(0, name.find_first_of(".["));
}

}  // namespace

const std::vector<AttributeName>& attributeNames() {
  static const std::vector<AttributeName> names = {{"position", SHADELAB_ATTRIBUTE_POSITION},
                                                   {"normal", SHADELAB_ATTRIBUTE_NORMAL},
                                                   {"uv", SHADELAB_ATTRIBUTE_UV},
                                                   {"tangent", SHADELAB_ATTRIBUTE_TANGENT},
                                                   {"bitangent", SHADELAB_ATTRIBUTE_BITANGENT},
                                                   {"color", SHADELAB_ATTRIBUTE_COLOR}};
  return names;
}

std::vector<std::string> customAttributeBindings(const std::map<std::string, std::string>& own) {
  // The lab's (and the lecture's), LearnOpenGL's and glslViewer's vertex attributes.
  static const std::map<std::string, std::string> known = {
      {"vPosition", "position"},  {"vNormal", "normal"},       {"vUV", "uv"},
      {"vTangent", "tangent"},    {"vColor", "color"},         {"aPos", "position"},
      {"aNormal", "normal"},      {"aTexCoords", "uv"},        {"aTexCoord", "uv"},
      {"aTangent", "tangent"},    {"aBitangent", "bitangent"}, {"aColor", "color"},
      {"a_position", "position"}, {"a_normal", "normal"},      {"a_texcoord", "uv"},
      {"a_tangent", "tangent"},   {"a_color", "color"}};
  std::map<std::string, std::string> all = known;
  for (const auto& [name, what] : own) all[name] = what;
  std::vector<std::string> out;
  for (const auto& [name, what] : all)
    for (const AttributeName& a : attributeNames())
      if (what == a.name) out.push_back(fmt::format("{}={}", name, a.location));
  return out;
}

std::vector<ActiveUniform> activeUniforms(GLuint program) {
  std::vector<ActiveUniform> out;
  GLint count = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  for (GLuint i = 0; i < GLuint(count); ++i) {
    char name[256];
    GLsizei length = 0;
    GLint size = 0, block = -1;
    GLenum type = 0;
    glGetActiveUniform(program, i, sizeof name, &length, &size, &type, name);
    glGetActiveUniformsiv(program, 1, &i, GL_UNIFORM_BLOCK_INDEX, &block);
    if (block >= 0 || std::string_view(name).starts_with("gl_")) continue;
    std::string n(name, size_t(length));
    // An array of a basic type is one entry, "x[0]", of `size` elements.
    bool array = n.size() > 3 && n.ends_with("[0]");
    std::string stem = array ? n.substr(0, n.size() - 3) : n;
    for (GLint e = 0; e < (array ? size : 1); ++e) {
      std::string element = array ? fmt::format("{}[{}]", stem, e) : n;
      out.push_back({element, type, glGetUniformLocation(program, element.c_str())});
    }
  }
  return out;
}

std::vector<std::pair<std::string, GLenum>> activeAttributes(GLuint program) {
  std::vector<std::pair<std::string, GLenum>> out;
  GLint count = 0;
  glGetProgramiv(program, GL_ACTIVE_ATTRIBUTES, &count);
  for (GLuint i = 0; i < GLuint(count); ++i) {
    char name[256];
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveAttrib(program, i, sizeof name, &length, &size, &type, name);
    if (!std::string_view(name).starts_with("gl_")) out.emplace_back(name, type);
  }
  return out;
}

Result<ProgramFeeds> resolveFeeds(Program& program, const ProgramSources& sources,
                                  const Material& material,
                                  const std::vector<std::string>& labNames, bool screen) {
  const std::vector<Dialect>& known_dialects = screen ? screenDialects() : dialects();
  ProgramFeeds out;
  std::vector<ActiveUniform> uniforms = activeUniforms(program.id());
  std::vector<std::string> known;  // every name something could feed, for "did you mean"
  for (const auto& [name, feed] : material.bind) known.push_back(name);
  for (const Dialect& d : known_dialects)
    for (const DialectName& n : d.names) known.push_back(n.uniform);
  known.insert(known.end(), labNames.begin(), labNames.end());
  for (const auto& [name, value] : material.uniforms) known.push_back(name);

  auto take = [&](const ActiveUniform& u, int index, const std::string& text,
                  const std::string& origin) -> Result<bool> {
    std::string chosen;
    Feed feed;
    std::stringstream alternatives(text);
    Shape wanted = Shape::Float;
    for (std::string alt; std::getline(alternatives, alt, '|');) {
      auto f = parseFeed(alt);
      if (!f) return f.error();
      wanted = feedShape(*f);
      // A number goes into a vector too, in every component ("u_tex0Resolution": 0).
      bool splat = f->value == SystemValue::Constant && fits(Shape::Vec3, u.type);
      if (fits(wanted, u.type) || splat) {
        feed = *f;
        chosen = alt;
        break;
      }
    }
    if (chosen.empty()) {
      if (origin != "bind") return false;  // a dialect's name of another type: not that name
      std::string where = declaration(sources, "uniform", baseName(u.name));
      return makeError("{}uniform '{}' is a {}, and {} is a {}", where.empty() ? "" : where + ": ",
                       u.name, glTypeName(u.type), text, feedShapeName(wanted));
    }
    out.uniforms.push_back({u, feed, index, origin});
    out.described.push_back(
        fmt::format("uniform {} {}: {} ({})", glTypeName(u.type), u.name, chosen, origin));
    return true;
  };

  // An explicit binding that names no uniform the program declares is a mistake.
  for (const auto& entry : material.bind) {
    const std::string& name = entry.first;
    const std::string pat = pattern(name).first;
    bool active = std::any_of(uniforms.begin(), uniforms.end(), [&](const ActiveUniform& u) {
      return u.name == name || pattern(u.name).first == pat;
    });
    if (!active && declaration(sources, "uniform", baseName(name)).empty()) {
      std::vector<std::string> names;
      for (const ActiveUniform& u : uniforms) names.push_back(pattern(u.name).first);
      std::string near = nearestName(name, names);
      return makeError("bind: '{}' is not a uniform of {} + {}{}", name, material.vertexShader,
                       material.fragmentShader,
                       near.empty() ? "" : fmt::format(": did you mean {}?", near));
    }
  }
  for (const ActiveUniform& u : uniforms) {
    auto [uniformPattern, uniformIndex] = pattern(u.name);
    const std::string pat = uniformPattern;
    const int index = uniformIndex;
    bool fed = false;
    for (const std::string& key : {u.name, pat}) {
      auto it = material.bind.find(key);
      if (fed || it == material.bind.end()) continue;
      auto r = take(u, index, it->second, "bind");
      if (!r) return r.error();
      fed = *r;
    }
    if (fed) continue;
    // The lab's own, whole or an element of its array (fur's pastToWorld[k]).
    auto isLab = [&](const std::string& n) {
      return std::find(labNames.begin(), labNames.end(), n) != labNames.end();
    };
    if (isLab(u.name) || isLab(baseName(u.name)) || material.uniforms.count(u.name)) {
      out.described.push_back(
          fmt::format("uniform {} {}: {}", glTypeName(u.type), u.name,
                      material.uniforms.count(u.name) ? "its Param" : "the lab"));
      continue;
    }
    for (const Dialect& d : known_dialects) {
      for (const DialectName& n : d.names) {
        if (fed || (u.name != n.uniform && pat != n.uniform)) continue;
        auto r = take(u, index, n.feed, d.name);
        if (!r) return r.error();
        fed = *r;
      }
    }
    if (fed) continue;
    std::string where = declaration(sources, "uniform", baseName(u.name));
    std::string near = nearestName(u.name, known);
    out.warnings.push_back(
        fmt::format("{}uniform '{}' is never set{}", where.empty() ? "" : where + ": ", u.name,
                    near.empty() ? "" : fmt::format(": did you mean {}?", near)));
    out.described.push_back(
        fmt::format("uniform {} {}: nothing (it stays 0)", glTypeName(u.type), u.name));
  }
  std::vector<std::string> attributes = customAttributeBindings(material.attributes);
  for (const auto& attribute : activeAttributes(program.id())) {
    const std::string& name = attribute.first;
    const GLenum type = attribute.second;
    auto bound = std::find_if(attributes.begin(), attributes.end(), [&](const std::string& a) {
      return a.substr(0, a.find('=')) == name;
    });
    if (bound != attributes.end()) {
      GLuint location = GLuint(std::atoi(bound->c_str() + bound->find('=') + 1));
      for (const AttributeName& a : attributeNames())
        if (a.location == location)
          out.described.push_back(
              fmt::format("attribute {} {}: {}", glTypeName(type), name, a.name));
      continue;
    }
    std::string where = declaration(sources, "(in|attribute)", name);
    std::vector<std::string> names;
    for (const std::string& a : attributes) names.push_back(a.substr(0, a.find('=')));
    std::string near = nearestName(name, names);
    out.warnings.push_back(fmt::format("{}attribute '{}' is never fed{}",
                                       where.empty() ? "" : where + ": ", name,
                                       near.empty() ? ": name it in the material's \"attributes\""
                                                    : fmt::format(": did you mean {}?", near)));
    out.described.push_back(fmt::format("attribute {} {}: nothing", glTypeName(type), name));
  }
  return out;
}

namespace {

struct Value {
  glm::mat4 m{1.0f};
  glm::vec4 v{0.0f};
  bool matrix = false;
  bool integer = false;
};

Value vec(glm::vec3 v, float w) {
  return {.v = glm::vec4(v, w)};
}

Value evaluate(const Feed& f, int index, const FeedContext& c) {
  const Scene& s = *c.scene;
  glm::mat4 modelView = c.view * c.world;
  int lightIndex = f.eachLight ? index : f.light;
  const Light* light = c.lights && lightIndex >= 0 && size_t(lightIndex) < c.lights->size()
                           ? &(*c.lights)[size_t(lightIndex)]
                           : nullptr;
  auto number = [](float x, bool integer = false) {
    return Value{.v = glm::vec4(x), .integer = integer};
  };
  switch (f.value) {
    case SystemValue::Transform:
      return {.m = c.projection * modelView, .matrix = true};
    case SystemValue::ToWorld:
      return {.m = c.world, .matrix = true};
    case SystemValue::NormalToWorld:
      return {.m = glm::mat4(glm::transpose(glm::inverse(glm::mat3(c.world)))), .matrix = true};
    case SystemValue::View:
      return {.m = c.view, .matrix = true};
    case SystemValue::Projection:
      return {.m = c.projection, .matrix = true};
    case SystemValue::ViewProjection:
      return {.m = c.projection * c.view, .matrix = true};
    case SystemValue::ModelView:
      return {.m = modelView, .matrix = true};
    case SystemValue::NormalMatrix:
      return {.m = glm::mat4(glm::transpose(glm::inverse(glm::mat3(modelView)))), .matrix = true};
    case SystemValue::CameraEye:
      return vec(s.camera.eye, 1.0f);
    case SystemValue::CameraTarget:
      return vec(s.camera.target, 1.0f);
    case SystemValue::CameraDirection:
      return vec(glm::normalize(s.camera.target - s.camera.eye), 0.0f);
    case SystemValue::CameraDistance:
      return number(glm::length(s.camera.target - s.camera.eye));
    case SystemValue::CameraNear:
      return number(s.camera.near);
    case SystemValue::CameraFar:
      return number(s.camera.far);
    case SystemValue::LightsCount:
      return number(float(c.lights ? c.lights->size() : 0), true);
    case SystemValue::LightPosition:
      return light ? vec(light->position, 1.0f) : Value{};
    case SystemValue::LightColor:
      return light ? vec(light->color, 1.0f) : Value{};
    case SystemValue::LightSpecular:
      return light ? vec(light->specular, 1.0f) : Value{};
    case SystemValue::LightDirection:
      return light ? vec(lightDirection(*light), 0.0f) : Value{};
    case SystemValue::LightType:
      return number(light ? float(light->type) : 0.0f, true);
    case SystemValue::LightAngle:
      return number(light ? light->angle : 0.0f);
    case SystemValue::LightCosInner:
      return number(light ? std::cos(light->angle * (1.0f - light->softness)) : 0.0f);
    case SystemValue::LightCosOuter:
      return number(light ? std::cos(light->angle) : 0.0f);
    case SystemValue::Ambient:
      return vec(s.ambient, 1.0f);
    case SystemValue::Exposure:
      return number(s.exposure);
    case SystemValue::Time:
      return number(s.time);
    case SystemValue::TimeDelta:
      return number(s.inputs.timeDelta);
    case SystemValue::Frame:
      return number(float(s.inputs.frame), true);
    case SystemValue::Resolution:
      return {.v = glm::vec4(c.resolution, 1.0f, 0.0f)};
    case SystemValue::Mouse:
      return {.v = s.inputs.mouse};
    case SystemValue::Date:
      return {.v = s.inputs.date};
    case SystemValue::MaterialColor:
      return vec(c.material->color, 1.0f);
    case SystemValue::MaterialSpecular:
      return vec(c.material->specular, 1.0f);
    case SystemValue::MaterialShininess:
      return number(c.material->shininess);
    case SystemValue::Texture:
      return number(float(c.units[0]), true);
    case SystemValue::NormalMap:
      return number(float(c.units[1]), true);
    case SystemValue::EmissiveMap:
      return number(float(c.units[2]), true);
    case SystemValue::WhiteTexture:
      return number(float(c.units[3]), true);
    case SystemValue::FrameRate:
      return number(s.inputs.timeDelta > 0.0f ? 1.0f / s.inputs.timeDelta : 60.0f);
    case SystemValue::SampleRate:
      return number(44100.0f);
    case SystemValue::Channel:
      return number(float(f.light >= 0 && f.light < 4 ? c.channelUnits[f.light] : 0), true);
    case SystemValue::ChannelResolution: {
      int which = f.eachLight ? index : f.light;
      return {
          .v = glm::vec4(which >= 0 && which < 4 ? c.channelSizes[which] : glm::vec3(0.0f), 0.0f)};
    }
    case SystemValue::Param: {
      auto it = c.material->uniforms.find(f.param);
      if (it == c.material->uniforms.end()) return {};
      return std::visit(
          [](auto x) -> Value {
            if constexpr (std::is_same_v<decltype(x), glm::vec3>)
              return vec(x, 1.0f);
            else
              return Value{.v = glm::vec4(float(x))};
          },
          it->second);
    }
    case SystemValue::Constant:
      return number(f.constant);
  }
  return {};
}

}  // namespace

void applyFeeds(const ProgramFeeds& feeds, const FeedContext& context) {
  for (const UniformFeed& u : feeds.uniforms) {
    Value v = evaluate(u.feed, u.index, context);
    GLint at = u.uniform.location;
    switch (u.uniform.type) {
      case GL_FLOAT_MAT4:
        glUniformMatrix4fv(at, 1, GL_FALSE, glm::value_ptr(v.m));
        break;
      case GL_FLOAT_MAT3: {
        glm::mat3 m(v.m);
        glUniformMatrix3fv(at, 1, GL_FALSE, glm::value_ptr(m));
        break;
      }
      case GL_FLOAT_VEC4:
        glUniform4fv(at, 1, glm::value_ptr(v.v));
        break;
      case GL_FLOAT_VEC3:
        glUniform3fv(at, 1, glm::value_ptr(v.v));
        break;
      case GL_FLOAT_VEC2:
        glUniform2fv(at, 1, glm::value_ptr(v.v));
        break;
      case GL_FLOAT:
        glUniform1f(at, v.v.x);
        break;
      case GL_UNSIGNED_INT:
        glUniform1ui(at, GLuint(std::max(0.0f, std::round(v.v.x))));
        break;
      default:
        glUniform1i(at, GLint(std::lround(v.v.x)));
        break;  // int, bool, samplers
    }
  }
}

}  // namespace shadelab
