// Feeds: a linked program's active uniforms and attributes resolved against the material's
// bindings, the lab's names and the dialects' (raster/dialect_names.h).
#include "raster/feeds.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "base/number.h"
#include "raster/dialect_names.h"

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
    case Shape::SamplerCube:
      return type == GL_SAMPLER_CUBE;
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
  std::map<std::string, std::string> all = dialectAttributes();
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

namespace {

// Resolves one program's feeds: its explicit bindings, then the lab's own names and Params,
// then the dialects' names; what nothing feeds is a warning naming its declaration.
class FeedResolver {
 public:
  FeedResolver(Program& program, const ProgramSources& sources, const Material& material,
               const std::vector<std::string>& labNames, bool screen)
      : program_(program),
        sources_(sources),
        material_(material),
        labNames_(labNames),
        dialects_(screen ? screenDialects() : surfaceDialects()),
        uniforms_(activeUniforms(program.id())) {
    // Every name something could feed, for "did you mean".
    for (const auto& [name, feed] : material.bind) known_.push_back(name);
    for (const Dialect& d : dialects_)
      for (const DialectName& n : d.names) known_.push_back(n.uniform);
    // The lab's own names but those no user binds (its shadow arrays, its resolve's samples).
    static const char* const internal[] = {"shadowMaps",       "shadowDepths", "sceneSamples",
                                           "shadelabRecords",  "pastToWorld",  "shellBase",
                                           "shadelab_cubeFace"};
    for (const std::string& n : labNames)
      if (std::find(std::begin(internal), std::end(internal), n) == std::end(internal))
        known_.push_back(n);
    for (const auto& [name, value] : material.uniforms) known_.push_back(name);
  }

  Result<ProgramFeeds> run() {
    if (auto r = checkBindings(); !r) return r.error();
    for (const ActiveUniform& u : uniforms_)
      if (auto r = resolve(u); !r) return r.error();
    resolveAttributes();
    return std::move(out_);
  }

 private:
  // The first of `text`'s alternatives the uniform's type fits; false where none does (for a
  // dialect's name: not that name), an error for an explicit binding.
  Result<bool> take(const ActiveUniform& u, int index, const std::string& text,
                    const std::string& origin) {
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
      // A channel is a cube map or a volume where its pass makes it one (Shadertoy's inputs).
      bool cube = f->value == SystemValue::Channel &&
                  (u.type == GL_SAMPLER_CUBE || u.type == GL_SAMPLER_3D);
      if (fits(wanted, u.type) || splat || cube) {
        feed = *f;
        chosen = alt;
        break;
      }
    }
    if (chosen.empty()) {
      if (origin != "bind") return false;
      std::string where = declaration(sources_, "uniform", baseName(u.name));
      return makeError("{}uniform '{}' is a {}, and {} is a {}", where.empty() ? "" : where + ": ",
                       u.name, glTypeName(u.type), text, feedShapeName(wanted));
    }
    out_.uniforms.push_back({u, feed, index, origin});
    out_.described.push_back(
        fmt::format("uniform {} {}: {} ({})", glTypeName(u.type), u.name, chosen, origin));
    return true;
  }

  // An explicit binding that names no uniform the program declares is a mistake.
  Result<void> checkBindings() const {
    for (const auto& entry : material_.bind) {
      const std::string& name = entry.first;
      const std::string pat = pattern(name).first;
      bool active = std::any_of(uniforms_.begin(), uniforms_.end(), [&](const ActiveUniform& u) {
        return u.name == name || pattern(u.name).first == pat;
      });
      if (active || !declaration(sources_, "uniform", baseName(name)).empty()) continue;
      std::vector<std::string> names;
      for (const ActiveUniform& u : uniforms_) names.push_back(pattern(u.name).first);
      std::string near = nearestName(name, names);
      return makeError("bind: '{}' is not a uniform of {} + {}{}", name, material_.vertexShader,
                       material_.fragmentShader,
                       near.empty() ? "" : fmt::format(": did you mean {}?", near));
    }
    return {};
  }

  bool isLab(const std::string& n) const {
    return std::find(labNames_.begin(), labNames_.end(), n) != labNames_.end();
  }

  Result<void> resolve(const ActiveUniform& u) {
    const auto [pat, index] = pattern(u.name);
    bool fed = false;
    for (const std::string& key : {u.name, pat}) {
      auto it = material_.bind.find(key);
      if (fed || it == material_.bind.end()) continue;
      auto r = take(u, index, it->second, "bind");
      if (!r) return r.error();
      fed = *r;
    }
    if (fed) return {};
    // The lab's own, whole or an element of its array (fur's pastToWorld[k]).
    if (isLab(u.name) || isLab(baseName(u.name)) || material_.uniforms.count(u.name)) {
      out_.described.push_back(
          fmt::format("uniform {} {}: {}", glTypeName(u.type), u.name,
                      material_.uniforms.count(u.name) ? "its Param" : "the lab"));
      return {};
    }
    for (const Dialect& d : dialects_)
      for (const DialectName& n : d.names) {
        if (fed || (u.name != n.uniform && pat != n.uniform)) continue;
        auto r = take(u, index, n.feed, d.name);
        if (!r) return r.error();
        fed = *r;
      }
    if (fed) return {};
    std::string where = declaration(sources_, "uniform", baseName(u.name));
    std::string near = nearestName(u.name, known_);
    out_.warnings.push_back(
        fmt::format("{}uniform '{}' is never set{}", where.empty() ? "" : where + ": ", u.name,
                    near.empty() ? "" : fmt::format(": did you mean {}?", near)));
    out_.described.push_back(
        fmt::format("uniform {} {}: nothing (it stays 0)", glTypeName(u.type), u.name));
    return {};
  }

  void resolveAttributes() {
    std::vector<std::string> attributes = customAttributeBindings(material_.attributes);
    for (const auto& attribute : activeAttributes(program_.id())) {
      const std::string& name = attribute.first;  // (a structured binding: not capturable in C++20)
      const GLenum type = attribute.second;
      auto bound = std::find_if(attributes.begin(), attributes.end(), [&](const std::string& a) {
        return a.substr(0, a.find('=')) == name;
      });
      if (bound != attributes.end()) {
        GLuint location = GLuint(std::atoi(bound->c_str() + bound->find('=') + 1));
        for (const AttributeName& a : attributeNames())
          if (a.location == location)
            out_.described.push_back(
                fmt::format("attribute {} {}: {}", glTypeName(type), name, a.name));
        continue;
      }
      std::string where = declaration(sources_, "(in|attribute)", name);
      std::vector<std::string> names;
      for (const std::string& a : attributes) names.push_back(a.substr(0, a.find('=')));
      std::string near = nearestName(name, names);
      out_.warnings.push_back(
          fmt::format("{}attribute '{}' is never fed{}", where.empty() ? "" : where + ": ", name,
                      near.empty() ? ": name it in the material's \"attributes\""
                                   : fmt::format(": did you mean {}?", near)));
      out_.described.push_back(fmt::format("attribute {} {}: nothing", glTypeName(type), name));
    }
  }

  Program& program_;
  const ProgramSources& sources_;
  const Material& material_;
  const std::vector<std::string>& labNames_;
  const std::vector<Dialect>& dialects_;
  std::vector<ActiveUniform> uniforms_;
  std::vector<std::string> known_;
  ProgramFeeds out_;
};

}  // namespace

Result<ProgramFeeds> resolveFeeds(Program& program, const ProgramSources& sources,
                                  const Material& material,
                                  const std::vector<std::string>& labNames, bool screen) {
  return FeedResolver(program, sources, material, labNames, screen).run();
}

}  // namespace shadelab
