// Scene files: the document checked at load, its Params (declared, and annotated in its
// shaders), the common Params' defaults from its camera and lights, and the Demo that builds it.
#include "scenefile/scene_file.h"

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

#include <glm/geometric.hpp>

#include "base/file.h"
#include "base/shader_source.h"
#include "scenefile/animation.h"
#include "scenefile/document.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;
using scene_file::Doc;

constexpr uint64_t kMaxSceneFileBytes = 16u << 20;

// A declared Param's default (and choices), by its type.
Result<void> paramValue(const JsonValue& v, const std::string& type, Param& p) {
  JsonValue def = v.at("default");
  float lo = p.min, hi = p.max;
  if (type == "bool") {
    auto b = def.boolean();
    if (!b) return b.error();
    p.type = ParamType::Bool, p.value = *b;
  } else if (type == "int") {
    auto i = def.integer(int(std::max(lo, -2e9f)), int(std::min(hi, 2e9f)));
    if (!i) return i.error();
    p.type = ParamType::Int, p.value = *i;
  } else if (type == "float") {
    auto f = def.number(lo, hi);
    if (!f) return f.error();
    p.type = ParamType::Float, p.value = *f;
  } else if (type == "vec3" || type == "color") {
    if (type == "color" && lo < 0.0f) return v.at("min").fail("a color's min is 0");
    auto c = def.vec3(lo, hi);
    if (!c) return c.error();
    p.type = type == "vec3" ? ParamType::Vec3 : ParamType::Color, p.value = *c;
  } else if (type == "choice") {
    if (!v.has("choices") || !v.at("choices").isArray() || v.at("choices").size() == 0)
      return v.fail("a choice Param lists its \"choices\"");
    for (size_t i = 0; i < v.at("choices").size(); ++i) {
      auto c = v.at("choices").at(i).string();
      if (!c) return c.error();
      p.choices.push_back(*c);
    }
    auto d = def.string();
    if (!d) return d.error();
    if (std::find(p.choices.begin(), p.choices.end(), *d) == p.choices.end())
      return def.fail("\"{}\" is not one of its choices", printable(*d));
    p.type = ParamType::Choice, p.value = *d;
  } else {
    auto d = def.string();
    if (!d) return d.error();
    p.type = ParamType::Path, p.value = *d;
  }
  return {};
}

Result<Param> declaredParam(const JsonValue& v, const Params& common) {
  if (auto r = v.checkObject({"name", "type", "default", "min", "max", "description", "choices"});
      !r)
    return r.error();
  for (const char* key : {"name", "type", "default"})
    if (!v.has(key)) return v.fail("a Param has a \"{}\"", key);
  auto name = v.at("name").string();
  if (!name) return name.error();
  if (name->empty() || name->size() > 64 ||
      name->find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._") !=
          std::string::npos)
    return v.at("name").fail("\"{}\": a Param name is letters, digits, '.' and '_'",
                             printable(*name));
  if (common.has(*name))
    return v.at("name").fail(
        "\"{}\" is a common Param already (set it from the file's camera, "
        "lights or exposure)",
        *name);
  auto type = v.at("type").choice({"bool", "int", "float", "vec3", "color", "choice", "path"});
  if (!type) return type.error();
  Param p{.name = *name};
  if (v.has("description")) {
    auto d = v.at("description").string();
    if (!d) return d.error();
    p.description = *d;
  }
  JsonValue def = v.at("default");
  if (def.paramReference()) return def.fail("a Param's default is a value, not a reference");
  float lo = -1e30f, hi = 1e30f;
  if (*type == "int" || *type == "float" || *type == "vec3" || *type == "color") {
    if (!v.has("min") || !v.has("max")) return v.fail("a {} Param has \"min\" and \"max\"", *type);
    auto mn = v.at("min").number(), mx = v.at("max").number();
    if (!mn || !mx) return (!mn ? mn : mx).error();
    if (!(*mn <= *mx)) return v.fail("min {} is above max {}", *mn, *mx);
    lo = *mn, hi = *mx;
  }
  p.min = lo, p.max = hi;
  if (auto r = paramValue(v, *type, p); !r) return r.error();
  p.defaultValue = p.value;
  return p;
}

// A light's type, direction, angle, softness and radius.
Result<void> lightShape(const JsonValue& l, LightDefaults& ld) {
  if (l.has("type")) {
    auto t = l.at("type").choice({kLightTypeNames[0], kLightTypeNames[1], kLightTypeNames[2]});
    if (!t) return t.error();
    for (int i = 0; i < 3; ++i)
      if (*t == kLightTypeNames[i]) ld.type = LightType(i);
  }
  if (l.has("direction")) {
    auto v = l.at("direction").vec3(-1.0f, 1.0f);
    if (!v) return v.error();
    if (!(glm::length(*v) > 1e-6f)) return l.at("direction").fail("a direction cannot be zero");
    ld.direction = *v;
  }
  for (auto [key, out, lo, hi] : {std::tuple{"angle", &ld.angle, 0.01f, 1.5f},
                                  std::tuple{"softness", &ld.softness, 0.0f, 1.0f},
                                  std::tuple{"radius", &ld.radius, 0.0f, 100.0f}})
    if (l.has(key)) {
      auto f = l.at(key).number(lo, hi);
      if (!f) return f.error();
      *out = *f;
    }
  return {};
}

Result<void> cameraDefaults(const JsonValue& c, CommonDefaults& d) {
  if (auto r = c.checkObject({"eye", "target", "up", "fov"}); !r) return r.error();
  for (auto [key, out] :
       {std::pair{"eye", &d.eye}, std::pair{"target", &d.target}, std::pair{"up", &d.up}})
    if (c.has(key)) {
      auto v = c.at(key).vec3(-1000.0f, 1000.0f);
      if (!v) return v.error();
      *out = *v;
    }
  if (c.has("fov")) {
    auto f = c.at("fov").number(0.05f, 3.0f);
    if (!f) return f.error();
    d.fov = *f;
  }
  return {};
}

Result<void> shadowMapDefaults(const JsonValue& s, CommonDefaults& d) {
  if (auto r = s.checkObject({"size", "bias", "normal_offset", "pcf", "samples"}); !r)
    return r.error();
  for (auto [key, out, lo, hi] : {std::tuple{"size", &d.shadowMap.mapSize, 16, 8192},
                                  std::tuple{"pcf", &d.shadowMap.pcf, 1, 15},
                                  std::tuple{"samples", &d.shadowMap.areaSamples, 1, 1024}})
    if (s.has(key)) {
      auto v = s.at(key).integer(lo, hi);
      if (!v) return v.error();
      *out = *v;
    }
  for (auto [key, out] : {std::pair{"bias", &d.shadowMap.bias},
                          std::pair{"normal_offset", &d.shadowMap.normalOffset}})
    if (s.has(key)) {
      auto v = s.at(key).number(0.0f, 50.0f);
      if (!v) return v.error();
      *out = *v;
    }
  return {};
}

Result<LightDefaults> lightDefaults(const JsonValue& l) {
  if (auto r = l.checkObject({"position", "color", "specular", "on", "type", "direction", "angle",
                              "softness", "radius"});
      !r)
    return r.error();
  LightDefaults ld;
  if (l.has("position")) {
    auto p = l.at("position").vec3(-1000.0f, 1000.0f);
    if (!p) return p.error();
    ld.position = *p;
  }
  for (const char* key : {"color", "specular"})
    if (l.has(key)) {
      auto c = l.at(key).vec3(0.0f, 1000.0f);
      if (!c) return c.error();
      (std::string(key) == "color" ? ld.color : ld.specular.emplace()) = *c;
    }
  if (l.has("on")) {
    auto on = l.at("on").boolean();
    if (!on) return on.error();
    ld.on = *on;
  }
  if (auto r = lightShape(l, ld); !r) return r.error();
  return ld;
}

Result<CommonDefaults> commonDefaults(const JsonValue& root) {
  CommonDefaults d{.lights = {}, .specular = true, .exposure = 1.0f, .mesh = false};
  if (root.has("camera"))
    if (auto r = cameraDefaults(root.at("camera"), d); !r) return r.error();
  if (root.has("shadows")) {
    auto s = root.at("shadows").boolean();
    if (!s) return s.error();
    d.shadows = *s;
  }
  if (root.has("shadow_map"))
    if (auto r = shadowMapDefaults(root.at("shadow_map"), d); !r) return r.error();
  if (root.has("exposure")) {
    auto e = root.at("exposure").number(0.0f, 1000.0f);
    if (!e) return e.error();
    d.exposure = *e;
  }
  if (!root.has("lights")) return d;
  JsonValue lights = root.at("lights");
  if (!lights.isArray()) return lights.fail("expected an array of lights");
  if (lights.size() > size_t(kMaxLights))
    return lights.fail("{} lights; the rasterizer draws at most {}", lights.size(), kMaxLights);
  for (size_t i = 0; i < lights.size(); ++i) {
    auto ld = lightDefaults(lights.at(i));
    if (!ld) return ld.error();
    d.lights.push_back(*ld);
  }
  return d;
}

// The custom materials' and the passes' annotated uniforms, each a Param unless the file
// declares one of the same name.
Result<void> annotations(Doc& doc, const JsonValue& root, std::vector<Param>& params) {
  // (Read before the materials and passes are checked: a technique that is not a string is
  // theirs to name, not an exception here — found by scripts/fuzz scene.)
  struct Source {
    std::string key;  // Doc::annotated's
    JsonValue where;
    const char* stage;
    bool mayBeMissing;  // a pass's: upload reports a missing file, once the passes are checked
  };
  std::vector<Source> files;
  if (root.has("materials") && root.at("materials").isObject()) {
    JsonValue materials = root.at("materials");
    for (const auto& [name, m] : materials.json().items())
      if (m.is_object() && m.contains("technique") && m["technique"] == "custom")
        for (const char* stage : {"vertex", "fragment"})
          if (m.contains(stage) && m[stage].is_string())
            files.push_back({name, materials.at(name.c_str()), stage, false});
  }
  if (root.has("passes") && root.at("passes").isArray()) {
    JsonValue passes = root.at("passes");
    for (size_t i = 0; i < passes.size() && i < 16; ++i)
      if (passes.at(i).isObject() && passes.at(i).json().contains("fragment") &&
          passes.at(i).json()["fragment"].is_string())
        files.push_back({scene_file::passKey(i), passes.at(i), "fragment", true});
  }
  for (const Source& f : files) {
    std::string path = scene_file::resolvePath(doc, f.where.json().at(f.stage).get<std::string>());
    if (f.mayBeMissing && !fs::is_regular_file(path)) continue;
    auto bytes = readFile(path, 1u << 20);
    if (!bytes) return f.where.at(f.stage).fail("{}", bytes.error().message);
    auto found = annotatedUniforms(
        std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()), path);
    if (!found) return found.error();
    for (ShaderParam& p : *found) {
      auto same = std::find_if(params.begin(), params.end(),
                               [&](const Param& q) { return q.name == p.param.name; });
      if (same == params.end())
        params.push_back(p.param);
      else if (same->type != p.param.type)
        return makeError("{}: uniform {} is a {} here and a {} Param elsewhere", path, p.param.name,
                         paramTypeName(p.param.type), paramTypeName(same->type));
      doc.annotated[f.key].push_back(std::move(p));
    }
  }
  return {};
}

// The file's own Params, then those its custom shaders annotate.
Result<std::vector<Param>> fileParams(Doc& doc, const JsonValue& root, const Params& common) {
  std::vector<Param> params;
  if (root.has("params")) {
    JsonValue list = root.at("params");
    if (!list.isArray()) return list.fail("expected an array of Params");
    for (size_t i = 0; i < list.size(); ++i) {
      auto p = declaredParam(list.at(i), common);
      if (!p) return p.error();
      for (const Param& q : params)
        if (q.name == p->name) return list.at(i).fail("a second Param named \"{}\"", q.name);
      params.push_back(std::move(*p));
    }
  }
  if (auto r = annotations(doc, root, params); !r) return r.error();
  return params;
}

}  // namespace

namespace {

Result<Demo> parseDocument(std::shared_ptr<Doc> doc, std::string_view text) {
  const std::string& path = doc->path;
  std::error_code ec;
  fs::path absolute = fs::absolute(fs::path(path), ec);
  doc->dir = (ec ? fs::path(path) : absolute).parent_path().string();
  auto json = parseJson(text, path);
  if (!json) return json.error();
  doc->json = std::move(*json);
  JsonValue root(doc->json, path, nullptr);
  if (auto r = root.checkObject(
          {"shadelab",   "description", "params",      "camera",        "exposure",   "ambient",
           "background", "lights",      "environment", "textures",      "shadow_map", "materials",
           "meshes",     "nodes",       "animation",   "mirror_method", "fur_lag",    "debug_view",
           "shadows",    "output",      "passes"});
      !r)
    return r.error();
  if (root.has("shadelab")) {
    auto version = root.at("shadelab").integer(1, 1);
    if (!version) return root.at("shadelab").fail("this shadelab reads scene files of version 1");
  }
  auto common = commonDefaults(root);
  if (!common) return common.error();
  Params commonParams;
  declareCommonParams(commonParams, *common);
  auto params = fileParams(*doc, root, commonParams);
  if (!params) return params.error();
  std::string description = "scene file " + path;
  if (root.has("description")) {
    auto d = root.at("description").string();
    if (!d) return d.error();
    description = *d;
  }
  Demo demo{.name = path,
            .description = description,
            .common = *common,
            .declare =
                [params = *params](Params& p) {
                  for (const Param& q : params) declareParam(p, q);
                },
            .build =
                [doc](const Params& p, std::vector<std::string>& warnings) {
                  return scene_file::build(*doc, p, warnings);
                },
            .motion = doc->json.contains("animation") ? doc->json["animation"].dump() : ""};
  // The animation parsed once, with the file's Params: every Param it reads checked over its
  // whole range, so that posing (with any values they take) cannot fail.
  auto animation = scene_file::parseAnimation(*doc, demoParams(demo));
  if (!animation) return animation.error();
  demo.animate = [animation = std::make_shared<const scene_file::Animation>(std::move(*animation))](
                     Scene& scene, const Params& p, float t) {
    scene_file::animate(*animation, scene, p, t);
  };
  // Everything the file names is read and checked now, at its defaults.
  std::vector<std::string> warnings;
  if (auto scene = demo.build(demoParams(demo), warnings); !scene) return scene.error();
  return demo;
}

}  // namespace

Result<Demo> parseSceneFile(std::string_view text, const std::string& path,
                            const std::string& confine) {
  auto doc = std::make_shared<Doc>();
  doc->path = path;
  doc->confine = confine;
  auto demo = parseDocument(doc, text);
  if (!doc->escaped.empty())  // what was read in its place (nothing) is not the mistake
    return makeError("{}: the path '{}' leaves the folder {}", path, doc->escaped, confine);
  return demo;
}

Result<Demo> loadSceneFile(const std::string& path, const std::string& confine) {
  if (!confine.empty() && !within(confine, path))
    return makeError("{}: the scene file lies outside the folder {}", path, confine);
  auto bytes = readFile(path, kMaxSceneFileBytes);
  if (!bytes) return bytes.error();
  return parseSceneFile(
      std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()), path, confine);
}

bool isSceneFile(const std::string& nameOrPath) {
  return nameOrPath.size() > 5 && nameOrPath.ends_with(".json");
}

bool isScreenShaderFile(const std::string& nameOrPath) {
  for (const char* ext : {".glsl", ".frag", ".fs"})
    if (nameOrPath.size() > std::string_view(ext).size() && nameOrPath.ends_with(ext)) return true;
  return false;
}

std::string sceneStem(const Demo& demo) {
  return isSceneFile(demo.name) || isScreenShaderFile(demo.name)
             ? fs::path(demo.name).stem().string()
             : demo.name;
}

namespace {

constexpr const char* kGlslViewerDefine = "GLSLVIEWER 340";

// glslViewer's buffers in one file (its DEFINES.md; counted as its text.cpp does): the distinct
// N of `#ifdef BUFFER_N`, `#if defined(BUFFER_N)` or `#elif defined(BUFFER_N)`, and of
// DOUBLE_BUFFER_N alike. Each is the same file run again with that define on top.
int countBranches(const std::string& text, const char* keyword) {
  std::regex re(fmt::format(
      R"((?:^\s*#(?:el)?if\s+defined\s*\(\s*{0}_(\d+)\s*\))|(?:^\s*#ifdef\s+{0}_(\d+)))", keyword));
  std::set<std::string> found;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, re)) found.insert(m[1].matched ? m[1].str() : m[2].str());
  }
  return int(found.size());
}

// The passes of one screen shader file: glslViewer's buffers (u_bufferN, each drawn with
// BUFFER_N defined), then its double buffers (u_doubleBufferN, DOUBLE_BUFFER_N: each reads its
// own previous frame), then the picture, each reading all of them as glslViewer feeds them.
Result<Json> screenPasses(const std::string& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  std::string fragment = fs::absolute(path).lexically_normal().string();
  int buffers = countBranches(*text, "BUFFER"), doubles = countBranches(*text, "DOUBLE_BUFFER");
  if (buffers + doubles > 4)
    return makeError("{}: {} buffers and {} double buffers: the lab gives a pass at most 4", path,
                     buffers, doubles);
  Json channels = Json::array(), bind = Json::object();
  std::vector<std::pair<std::string, std::string>> made;  // pass name, its define
  for (int i = 0; i < buffers + doubles; ++i) {
    bool single = i < buffers;
    int n = single ? i : i - buffers;
    std::string name = fmt::format("{}{}", single ? "buffer" : "doubleBuffer", n);
    made.emplace_back(name, fmt::format("{}_{}", single ? "BUFFER" : "DOUBLE_BUFFER", n));
    channels.push_back(name);
    if (text->find("u_" + name) != std::string::npos)
      bind["u_" + name] = fmt::format("channel{}", i);
  }
  // Its u_texN are the textures given to glslViewer, none here: the channels are the buffers.
  for (int i = 0; i < 4 && !made.empty(); ++i) {
    std::string tex = fmt::format("u_tex{}", i);
    if (text->find(tex) == std::string::npos) continue;
    bind[tex] = "white";
    if (text->find(tex + "Resolution") != std::string::npos) bind[tex + "Resolution"] = 0;
  }
  Json passes = Json::array();
  for (const auto& [name, define] : made)
    passes.push_back(
        {{"name", name}, {"fragment", fragment}, {"channels", channels}, {"defines", {define}}});
  for (Json& p : passes)
    if (!bind.empty()) p["bind"] = bind;
  Json image = {{"name", "image"}, {"fragment", fragment}};
  // A plain screen shader is glslViewer's: it may ask whether it runs there (DEFINES.md).
  if (!isShadertoy(ShaderSource{.text = *text})) {
    for (Json& p : passes) p["defines"].push_back(kGlslViewerDefine);
    image["defines"] = {kGlslViewerDefine};
  }
  if (!made.empty()) image["channels"] = channels;
  if (!bind.empty()) image["bind"] = bind;
  passes.push_back(image);
  return passes;
}

}  // namespace

Result<Demo> loadScreenShader(const std::string& path) {
  if (!fs::is_regular_file(path)) return makeError("{}: cannot open the shader", path);
  auto passes = screenPasses(path);
  if (!passes) return passes.error();
  // As the scene file that says it: its passes, the last one the picture.
  Json doc = {{"shadelab", 1},
              {"description", fmt::format("screen shader {}", fs::path(path).filename().string())},
              {"passes", *passes}};
  return parseSceneFile(doc.dump(), path);
}

Result<std::shared_ptr<const Demo>> openScene(const std::string& nameOrPath) {
  if (isScreenShaderFile(nameOrPath)) {
    auto demo = loadScreenShader(nameOrPath);
    if (!demo) return demo.error();
    return std::make_shared<const Demo>(std::move(*demo));
  }
  if (isSceneFile(nameOrPath)) {
    auto demo = loadSceneFile(nameOrPath);
    if (!demo) return demo.error();
    return std::make_shared<const Demo>(std::move(*demo));
  }
  const Demo* d = findDemo(nameOrPath);
  if (!d)
    return makeError("unknown scene '{}' (see `shadelab list`, or give a scene file: *.json)",
                     nameOrPath);
  return std::shared_ptr<const Demo>(std::shared_ptr<const Demo>(), d);
}

}  // namespace shadelab
