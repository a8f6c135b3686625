// A scene file's document as a Scene: textures, materials, meshes, the node tree, the sky; and
// its animation entries at time t.
#include <cmath>
#include <filesystem>
#include <functional>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "base/image_io.h"
#include "demos/scene_doc.h"
#include "scene/model.h"
#include "scene/procedural.h"
#include "scene/shapes.h"
#include "scene/surface_maps.h"
#include "scene/teapot.h"
#include "scene/transform.h"

namespace shadelab::scene_file {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxDepth = 256;  // the scene graph is walked recursively
// What a file's built-in shapes and procedural textures may add up to (models have their own
// loaders' limits): enough for any scene a person writes, not enough to exhaust the memory.
constexpr uint64_t kMaxShapeVertices = uint64_t(1) << 23;
constexpr uint64_t kMaxTexturePixels = uint64_t(1) << 26;

// Indices of what the document names, by name.
struct Names {
  std::map<std::string, int> textures, materials, meshes;
};

Result<int> lookup(const std::map<std::string, int>& table, const JsonValue& v, const char* what) {
  auto name = v.string();
  if (!name) return name.error();
  auto it = table.find(*name);
  if (it != table.end()) return it->second;
  std::string known;
  for (const auto& [k, i] : table) known += (known.empty() ? "" : ", ") + k;
  return v.fail("no {} named \"{}\" (the file has: {})", what, printable(*name),
                known.empty() ? "none" : known);
}

Result<Texture> texture(const Doc& doc, const JsonValue& v, const std::string& name) {
  if (auto r = v.checkObject({"file", "srgb", "anisotropy", "procedural", "size", "seed", "planks",
                              "squares", "a", "b", "density"});
      !r)
    return r.error();
  Texture t{.name = name};
  if (v.has("srgb")) {
    auto s = v.at("srgb").boolean();
    if (!s) return s.error();
    t.srgb = *s;
  }
  if (v.has("anisotropy")) {
    auto a = v.at("anisotropy").number(1.0f, 16.0f);
    if (!a) return a.error();
    t.anisotropy = *a;
  }
  if (v.has("file") == v.has("procedural"))
    return v.fail("a texture is a \"file\" or a \"procedural\" one, exactly one of them");
  auto intOr = [&](const char* key, int fallback, int lo, int hi) -> Result<int> {
    return v.has(key) ? v.at(key).integer(lo, hi) : Result<int>(fallback);
  };
  if (v.has("file")) {
    auto path = v.at("file").string();
    if (!path) return path.error();
    auto image = loadImage8(resolvePath(doc, *path));
    if (!image) return v.at("file").fail("{}", image.error().message);
    t.image = std::move(*image);
    return t;
  }
  auto kind = v.at("procedural").choice({"wood", "checker", "strands"});
  if (!kind) return kind.error();
  auto seed = intOr("seed", 1, 0, 1000000);
  if (!seed) return seed.error();
  if (*kind == "wood") {
    WoodDesc d;
    auto size = intOr("size", d.size, 4, 4096), planks = intOr("planks", d.planks, 1, 256);
    if (!size || !planks) return (!size ? size : planks).error();
    t.image = createWoodTexture({.size = *size, .planks = *planks, .seed = uint64_t(*seed)});
  } else if (*kind == "checker") {
    CheckerDesc d;
    auto size = intOr("size", d.size, 2, 4096), squares = intOr("squares", d.squares, 1, 1024);
    if (!size || !squares) return (!size ? size : squares).error();
    d.size = *size;
    d.squares = *squares;
    for (auto [key, color] : {std::pair{"a", &d.a}, std::pair{"b", &d.b}})
      if (v.has(key)) {
        auto c = v.at(key).vec3(0.0f, 1.0f);
        if (!c) return c.error();
        *color = *c;
      }
    t.image = createCheckerTexture(d);
  } else {
    auto size = intOr("size", 128, 4, 4096);
    if (!size) return size.error();
    float density = 0.6f;
    if (v.has("density")) {
      auto d = v.at("density").number(0.0f, 1.0f);
      if (!d) return d.error();
      density = *d;
    }
    t.image = createStrandTexture(*size, density, uint64_t(*seed));
    t.srgb = false;
    t.anisotropy = 1.0f;  // see Texture::anisotropy
  }
  return t;
}

// A number, bool or vec3 field of the material into `out`, when the key is there.
Result<void> field(const JsonValue& v, const char* key, float& out, float lo, float hi) {
  if (!v.has(key)) return {};
  auto r = v.at(key).number(lo, hi);
  if (!r) return r.error();
  out = *r;
  return {};
}
Result<void> field(const JsonValue& v, const char* key, bool& out) {
  if (!v.has(key)) return {};
  auto r = v.at(key).boolean();
  if (!r) return r.error();
  out = *r;
  return {};
}
Result<void> field(const JsonValue& v, const char* key, glm::vec3& out, float lo, float hi) {
  if (!v.has(key)) return {};
  auto r = v.at(key).vec3(lo, hi);
  if (!r) return r.error();
  out = *r;
  return {};
}

Result<void> furSettings(const JsonValue& v, const Names& names, Fur& fur) {
  if (auto r = v.checkObject(
          {"shells", "length", "strands", "strand_scale", "root_shade", "gravity", "lag_shells"});
      !r)
    return r.error();
  if (v.has("shells")) {
    auto s = v.at("shells").integer(1, 256);
    if (!s) return s.error();
    fur.shells = *s;
  }
  if (v.has("lag_shells")) {
    auto s = v.at("lag_shells").integer(1, 256);
    if (!s) return s.error();
    fur.lagShells = *s;
  }
  if (v.has("strands")) {
    auto t = lookup(names.textures, v.at("strands"), "texture");
    if (!t) return t.error();
    fur.strands = *t;
  }
  for (auto r : {field(v, "length", fur.length, 0.0f, 100.0f),
                 field(v, "strand_scale", fur.strandScale, 0.001f, 1000.0f),
                 field(v, "root_shade", fur.rootShade, 0.0f, 1.0f),
                 field(v, "gravity", fur.gravity, -100.0f, 100.0f)})
    if (!r) return r.error();
  return {};
}

bool isIdentifier(const std::string& s) {
  if (s.empty() || s.size() > 64 || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

Result<void> customShaders(const Doc& doc, const JsonValue& v, const std::string& name,
                           const Params& params, Material& m) {
  if (!v.has("fragment")) return v.fail("a custom material names its \"fragment\" shader");
  auto fragment = v.at("fragment").string();
  if (!fragment) return fragment.error();
  m.fragmentShader = resolvePath(doc, *fragment);
  m.vertexShader = "phong.vert";  // the built-in surface vertex stage, in the shader folder
  if (v.has("vertex")) {
    auto vertex = v.at("vertex").string();
    if (!vertex) return vertex.error();
    m.vertexShader = resolvePath(doc, *vertex);
  }
  if (v.has("trace_as")) {
    auto t = v.at("trace_as").choice({"diffuse", "phong", "blinn-phong", "envmap", "normalmap"});
    if (!t) return t.error();
    m.traceAs = *parseTechnique(*t);
  }
  auto it = doc.annotated.find(name);
  if (it != doc.annotated.end())
    for (const ShaderParam& p : it->second) {
      const Param* value = params.find(p.param.name);
      if (!value) continue;
      std::visit(
          [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (!std::is_same_v<T, std::string>) m.uniforms[p.param.name] = x;
          },
          value->value);
    }
  if (!v.has("uniforms")) return {};
  JsonValue u = v.at("uniforms");
  if (!u.isObject()) return u.fail("expected an object of uniform: value");
  for (const auto& [key, value] : u.json().items()) {
    if (!isIdentifier(key)) return u.fail("\"{}\" is not a GLSL uniform name", printable(key));
    JsonValue ref = u.at(key.c_str());
    if (value.is_boolean() || (ref.paramReference() && params.find(*ref.paramReference()) &&
                               params.find(*ref.paramReference())->type == ParamType::Bool)) {
      auto b = ref.boolean();
      if (!b) return b.error();
      m.uniforms[key] = *b;
    } else if (value.is_array() ||
               (ref.paramReference() && params.find(*ref.paramReference()) &&
                (params.find(*ref.paramReference())->type == ParamType::Vec3 ||
                 params.find(*ref.paramReference())->type == ParamType::Color))) {
      auto c = ref.vec3();
      if (!c) return c.error();
      m.uniforms[key] = *c;
    } else {
      auto f = ref.number();
      if (!f) return f.error();
      m.uniforms[key] = *f;  // the renderer converts to the uniform's declared type
    }
  }
  return {};
}

Result<Material> material(const Doc& doc, const JsonValue& v, const std::string& name,
                          const Names& names, const Params& params) {
  if (auto r = v.checkObject({"technique", "color", "texture", "specular", "shininess",
                              "reflectivity", "fresnel", "glossiness", "transmission", "ior",
                              "normal_map", "normal_decode", "normal_green", "normal_strength",
                              "fur", "vertex", "fragment", "trace_as", "uniforms"});
      !r)
    return r.error();
  Material m;
  if (v.has("technique")) {
    auto t = v.at("technique")
                 .choice({"diffuse", "phong", "blinn-phong", "envmap", "mirror", "normalmap", "fur",
                          "custom"});
    if (!t) return t.error();
    m.technique = *parseTechnique(*t);
  }
  for (auto r :
       {field(v, "color", m.color, 0.0f, 1000.0f), field(v, "specular", m.specular, 0.0f, 1000.0f),
        field(v, "shininess", m.shininess, 0.0f, 100000.0f),
        field(v, "reflectivity", m.reflectivity, 0.0f, 1.0f), field(v, "fresnel", m.fresnel),
        field(v, "glossiness", m.glossiness, 0.0f, 100000.0f),
        field(v, "transmission", m.transmission, 0.0f, 1.0f), field(v, "ior", m.ior, 1.0f, 4.0f),
        field(v, "normal_strength", m.normalStrength, 0.0f, 100.0f)})
    if (!r) return r.error();
  for (auto [key, slot] : {std::pair{"texture", &m.texture}, std::pair{"normal_map", &m.normalMap}})
    if (v.has(key)) {
      auto t = lookup(names.textures, v.at(key), "texture");
      if (!t) return t.error();
      *slot = *t;
    }
  if (v.has("normal_decode")) {
    auto d = v.at("normal_decode").choice({"exact", "slide47"});
    if (!d) return d.error();
    m.normalDecode = *d == "exact" ? NormalDecode::Exact : NormalDecode::Slide47;
  }
  if (v.has("normal_green")) {
    auto g = v.at("normal_green").choice({"opengl", "directx"});
    if (!g) return g.error();
    m.normalGreenDown = *g == "directx";
  }
  if (v.has("fur")) {
    if (m.technique != Technique::Fur) return v.at("fur").fail("only a fur material has fur");
    if (auto r = furSettings(v.at("fur"), names, m.fur); !r) return r.error();
  }
  bool custom = m.technique == Technique::Custom;
  for (const char* key : {"vertex", "fragment", "trace_as", "uniforms"})
    if (v.has(key) && !custom) return v.at(key).fail("only a custom material has \"{}\"", key);
  if (custom)
    if (auto r = customShaders(doc, v, name, params, m); !r) return r.error();
  return m;
}

Result<Mesh> mesh(const JsonValue& v) {
  if (auto r = v.checkObject({"shape", "half_size", "uv_repeat", "subdivisions", "radius", "slices",
                              "stacks", "major_radius", "minor_radius"});
      !r)
    return r.error();
  if (!v.has("shape")) return v.fail("a mesh names its \"shape\"");
  auto shape = v.at("shape").choice({"teapot", "plane", "sphere", "cube", "torus"});
  if (!shape) return shape.error();
  auto num = [&](const char* key, float fallback, float lo, float hi) -> Result<float> {
    return v.has(key) ? v.at(key).number(lo, hi) : Result<float>(fallback);
  };
  auto whole = [&](const char* key, int fallback, int lo, int hi) -> Result<int> {
    return v.has(key) ? v.at(key).integer(lo, hi) : Result<int>(fallback);
  };
  if (*shape == "teapot") {
    auto s = whole("subdivisions", TeapotDesc{}.subdivisions, 1, 64);
    if (!s) return s.error();
    return createTeapot({.subdivisions = *s});
  }
  if (*shape == "plane") {
    auto h = num("half_size", 1.0f, 1e-4f, 1e5f), u = num("uv_repeat", 1.0f, 1e-4f, 1e5f);
    auto s = whole("subdivisions", 1, 1, 1024);
    if (!h || !u || !s) return (!h ? h.error() : !u ? u.error() : s.error());
    return createPlane({.halfSize = *h, .uvRepeat = *u, .subdivisions = *s});
  }
  if (*shape == "sphere") {
    auto r = num("radius", 1.0f, 1e-4f, 1e5f);
    auto sl = whole("slices", 48, 3, 1024), st = whole("stacks", 24, 2, 1024);
    if (!r || !sl || !st) return (!r ? r.error() : !sl ? sl.error() : st.error());
    return createSphere({.radius = *r, .slices = *sl, .stacks = *st});
  }
  if (*shape == "cube") {
    auto h = num("half_size", 1.0f, 1e-4f, 1e5f);
    if (!h) return h.error();
    return createCube({.halfSize = *h});
  }
  auto R = num("major_radius", 1.0f, 1e-4f, 1e5f), r = num("minor_radius", 0.35f, 1e-4f, 1e5f);
  if (!R || !r) return (!R ? R : r).error();
  return createTorus({.majorRadius = *R, .minorRadius = *r});
}

}  // namespace

// translate * rotate (degrees about x, then y, then z) * scale.
Result<glm::mat4> nodeTransform(const JsonValue& v) {
  glm::vec3 t(0.0f), r(0.0f), s(1.0f);
  if (auto e = field(v, "translate", t, -1e6f, 1e6f); !e) return e.error();
  if (auto e = field(v, "rotate", r, -1e6f, 1e6f); !e) return e.error();
  if (v.has("scale")) {
    if (v.at("scale").json().is_number()) {
      auto f = v.at("scale").number(-1e6f, 1e6f);
      if (!f) return f.error();
      s = glm::vec3(*f);
    } else if (auto e = field(v, "scale", s, -1e6f, 1e6f); !e) {
      return e.error();
    }
  }
  glm::vec3 rad = glm::radians(r);
  return translate(t) * rotate(rad.z, {0, 0, 1}) * rotate(rad.y, {0, 1, 0}) *
         rotate(rad.x, {1, 0, 0}) * scale(s);
}

namespace {

struct Builder {
  const Doc& doc;
  const Params& params;
  std::vector<std::string>& warnings;
  Scene& scene;
  Names names;
  std::set<std::string> nodeNames;
  uint64_t vertices = 0, pixels = 0;

  Result<Node> node(const JsonValue& v, int depth) {
    if (depth > kMaxDepth) return v.fail("nodes nested deeper than {}", kMaxDepth);
    if (auto r = v.checkObject({"name", "mesh", "material", "model", "fit", "translate", "rotate",
                                "scale", "children", "show"});
        !r)
      return r.error();
    if (!v.has("name")) return v.fail("every node has a \"name\"");
    auto name = v.at("name").string();
    if (!name) return name.error();
    if (!nodeNames.insert(*name).second)
      return v.at("name").fail("a second node named \"{}\" (names are unique)", printable(*name));
    auto local = nodeTransform(v);
    if (!local) return local.error();
    Node n{.name = *name, .local = *local};
    if (v.has("show")) {
      auto show = v.at("show").boolean();
      if (!show) return show.error();
      if (!*show) return n;  // kept for animation, drawing nothing
    }
    if (v.has("material")) {
      auto m = lookup(names.materials, v.at("material"), "material");
      if (!m) return m.error();
      n.material = *m;
    }
    if (v.has("mesh") && v.has("model"))
      return v.fail("a node has a \"mesh\" or a \"model\", not both");
    if (v.has("mesh")) {
      auto m = lookup(names.meshes, v.at("mesh"), "mesh");
      if (!m) return m.error();
      n.mesh = *m;
    }
    if (v.has("model"))
      if (auto r = model(v, n); !r) return r.error();
    if (v.has("children")) {
      JsonValue children = v.at("children");
      if (!children.isArray()) return children.fail("expected an array of nodes");
      for (size_t i = 0; i < children.size(); ++i) {
        auto child = node(children.at(i), depth + 1);
        if (!child) return child.error();
        n.add(std::move(*child));
      }
    }
    return n;
  }

  // An OBJ or glTF model as the node's child, its materials made from the node's material.
  Result<void> model(const JsonValue& v, Node& n) {
    auto path = v.at("model").string();
    if (!path) return path.error();
    Material base = n.material >= 0 ? scene.materials[size_t(n.material)] : Material{};
    int fallback = n.material >= 0 ? n.material : scene.addMaterial(base);
    auto m = importModel(scene, resolvePath(doc, *path), base, fallback, warnings);
    if (!m) return v.at("model").fail("{}", m.error().message);
    if (v.has("fit")) {
      auto size = v.at("fit").number(1e-6f, 1e6f);
      if (!size) return size.error();
      if (auto r = fitModel(scene, *m, *size); !r)
        return v.at("model").fail("{}", r.error().message);
    }
    n.add(std::move(*m));
    return {};
  }

  template <class Make>
  Result<void> table(const char* key, std::map<std::string, int>& out, Make make) {
    JsonValue root(doc.json, doc.path, &params);
    if (!root.has(key)) return {};
    JsonValue t = root.at(key);
    if (!t.isObject()) return t.fail("expected an object of name: definition");
    for (const auto& [name, value] : t.json().items()) {
      auto index = make(t.at(name.c_str()), name);
      if (!index) return index.error();
      out[name] = *index;
    }
    return {};
  }

  Result<void> run() {
    JsonValue root(doc.json, doc.path, &params);
    if (auto r = table("textures", names.textures,
                       [&](const JsonValue& v, const std::string& name) -> Result<int> {
                         auto t = texture(doc, v, name);
                         if (!t) return t.error();
                         pixels += uint64_t(t->image.width) * uint64_t(t->image.height);
                         if (pixels > kMaxTexturePixels)
                           return v.fail("the textures add up to more than {} pixels",
                                         kMaxTexturePixels);
                         return scene.addTexture(std::move(*t));
                       });
        !r)
      return r;
    if (auto r = table("materials", names.materials,
                       [&](const JsonValue& v, const std::string& name) -> Result<int> {
                         auto m = material(doc, v, name, names, params);
                         if (!m) return m.error();
                         return scene.addMaterial(std::move(*m));
                       });
        !r)
      return r;
    if (auto r = table("meshes", names.meshes,
                       [&](const JsonValue& v, const std::string&) -> Result<int> {
                         auto m = mesh(v);
                         if (!m) return m.error();
                         vertices += m->vertexCount();
                         if (vertices > kMaxShapeVertices)
                           return v.fail("the meshes add up to more than {} vertices",
                                         kMaxShapeVertices);
                         return scene.addMesh(std::move(*m));
                       });
        !r)
      return r;
    if (!root.has("nodes")) return root.fail("a scene has \"nodes\"");
    JsonValue nodes = root.at("nodes");
    if (!nodes.isArray()) return nodes.fail("expected an array of nodes");
    for (size_t i = 0; i < nodes.size(); ++i) {
      auto n = node(nodes.at(i), 1);
      if (!n) return n.error();
      scene.root.add(std::move(*n));
    }
    return environment(root);
  }

  Result<void> environment(const JsonValue& root) {
    if (auto r = field(root, "ambient", scene.ambient, 0.0f, 1000.0f); !r) return r;
    if (auto r = field(root, "background", scene.background, 0.0f, 1000.0f); !r) return r;
    if (root.has("fur_lag")) {
      auto lag = root.at("fur_lag").number(0.0f, 10.0f);
      if (!lag) return lag.error();
      scene.lagStep = *lag;
    }
    if (root.has("mirror_method")) {
      auto m = root.at("mirror_method").choice({"stencil", "texture"});
      if (!m) return m.error();
      scene.mirrorMethod = *m == "stencil" ? MirrorMethod::Stencil : MirrorMethod::Texture;
    }
    if (!root.has("environment")) return {};
    JsonValue e = root.at("environment");
    if (auto r = e.checkObject({"sun", "file", "intensity"}); !r) return r;
    if (e.has("file")) {
      auto path = e.at("file").string();
      if (!path) return path.error();
      auto env = loadEnvironment(resolvePath(doc, *path));
      if (!env) return e.at("file").fail("{}", env.error().message);
      scene.environment = std::move(*env);
    } else {
      SkyDesc sky;
      if (auto r = field(e, "sun", sky.sunDirection, -1.0f, 1.0f); !r) return r;
      if (!(glm::length(sky.sunDirection) > 0.0f)) return e.at("sun").fail("the zero vector");
      scene.environment = createSky(sky);
    }
    float intensity = 1.0f;
    if (auto r = field(e, "intensity", intensity, 0.0f, 1000.0f); !r) return r;
    scene.environment.intensity = intensity;
    return {};
  }
};

}  // namespace

std::string resolvePath(const Doc& doc, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(doc.dir) / path).lexically_normal().string();
}

Result<Scene> build(const Doc& doc, const Params& params, std::vector<std::string>& warnings) {
  Scene scene;
  Builder b{doc, params, warnings, scene, {}, {}};
  if (auto r = b.run(); !r) return r.error();
  return scene;
}

}  // namespace shadelab::scene_file
