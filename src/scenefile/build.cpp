// A scene file's document as a Scene: textures, materials, meshes, the node tree, the sky; and
// its animation entries at time t.
#include <cmath>
#include <filesystem>
#include <functional>
#include <regex>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "base/file.h"
#include "import/model.h"
#include "scene/transform.h"
#include "scenefile/document.h"
#include "scenefile/pass_channels.h"
#include "scenefile/recipe_json.h"

namespace shadelab::scene_file {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxDepth = 256;  // the scene graph is walked recursively
// What a file's built-in shapes and procedural textures may add up to (models have their own
// loaders' limits): enough for any scene a person writes, not enough to exhaust the memory.
constexpr uint64_t kMaxShapeVertices = uint64_t(1) << 23;
constexpr uint64_t kMaxTexturePixels = uint64_t(1) << 26;

}  // namespace

namespace {

// "matrix": 16 numbers, column by column.
Result<glm::mat4> nodeMatrix(const JsonValue& v) {
  for (const char* key : {"translate", "rotate", "scale"})
    if (v.has(key)) return v.at(key).fail("a node has a \"matrix\" or \"{}\", not both", key);
  JsonValue m = v.at("matrix");
  if (!m.isArray() || m.size() != 16) return m.fail("expected 16 numbers, column by column");
  glm::mat4 out;
  for (size_t i = 0; i < 16; ++i) {
    auto x = m.at(i).number(-1e6f, 1e6f);
    if (!x) return x.error();
    out[int(i / 4)][int(i % 4)] = *x;
  }
  return out;
}

}  // namespace

// translate * rotate (degrees about x, then y, then z) * scale, or "matrix".
Result<glm::mat4> nodeTransform(const JsonValue& v) {
  if (v.has("matrix")) return nodeMatrix(v);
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
  return composeTransform(t, r, s);
}

glm::mat4 composeTransform(glm::vec3 t, glm::vec3 degrees, glm::vec3 s) {
  glm::vec3 rad = glm::radians(degrees);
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
  uint64_t vertices = 0, pixels = 0, volumeTexels = 0;

  Result<Node> node(const JsonValue& v, int depth) {
    if (depth > kMaxDepth) return v.fail("nodes nested deeper than {}", kMaxDepth);
    if (auto r = v.checkObject({"name", "mesh", "material", "model", "fit", "translate", "rotate",
                                "scale", "matrix", "children", "show"});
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
    if (auto r =
            table("volumes", names.volumes,
                  [&](const JsonValue& v, const std::string& name) { return volume(v, name); });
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
    if (auto r = passes(root); !r) return r;
    if (!root.has("nodes") && !scene.passes.empty()) return environment(root);
    if (!root.has("nodes")) return root.fail("a scene has \"nodes\" (or \"passes\")");
    JsonValue nodes = root.at("nodes");
    if (!nodes.isArray()) return nodes.fail("expected an array of nodes");
    for (size_t i = 0; i < nodes.size(); ++i) {
      auto n = node(nodes.at(i), 1);
      if (!n) return n.error();
      scene.root.add(std::move(*n));
    }
    return environment(root);
  }

  // "passes": [{"name", "fragment", "channels": [pass name | texture key | "scene" |
  // "scene.depth" | "environment" | {"source", sampler settings}] (scenefile/pass_channels.h),
  // "defines", "bind", "cube": a face's size}].
  Result<void> passes(const JsonValue& root) {
    if (!root.has("passes")) return {};
    JsonValue list = root.at("passes");
    if (!list.isArray() || list.size() == 0 || list.size() > 16)
      return list.fail("expected an array of 1 to 16 passes");
    std::map<std::string, int> named;
    for (size_t i = 0; i < list.size(); ++i) {
      JsonValue p = list.at(i);
      if (auto r = p.checkObject({"name", "fragment", "channels", "defines", "bind", "cube"}); !r)
        return r;
      auto name =
          p.has("name") ? p.at("name").string() : Result<std::string>(fmt::format("pass{}", i));
      if (!name) return name.error();
      if (!isIdentifier(*name) || *name == "scene" || *name == "environment" ||
          *name == "keyboard" || named.count(*name))
        return p.fail(
            "pass name \"{}\": expected a new identifier (not \"scene\", \"environment\" or "
            "\"keyboard\")",
            printable(*name));
      if (names.textures.count(*name))
        return p.fail("pass name \"{}\" is a texture's too", printable(*name));
      named[*name] = int(i);
      if (!p.has("fragment")) return p.fail("a pass names its \"fragment\" shader");
      auto fragment = p.at("fragment").string();
      if (!fragment) return fragment.error();
      scene.passes.push_back({.name = *name, .fragment = resolvePath(doc, *fragment)});
      if (auto r = passDefinesAndBindings(p, scene.passes.back()); !r) return r;
      scene.passes.back().uniforms = annotatedValues(doc, passKey(i), params);
      if (auto r = cubePass(p, i + 1 == list.size(), scene.passes.back()); !r) return r;
    }
    for (size_t i = 0; i < list.size(); ++i) {
      JsonValue p = list.at(i);
      if (!p.has("channels")) continue;
      JsonValue c = p.at("channels");
      if (!c.isArray() || c.size() > 4) return c.fail("expected an array of at most 4 channels");
      for (size_t k = 0; k < c.size(); ++k) {
        auto channel = passChannel(c.at(k), {named, names.textures, names.volumes});
        if (!channel) return channel.error();
        scene.passes[i].channels.push_back(*channel);
      }
    }
    return {};
  }

  // "volumes": {"name": {"file": "noise.bin"} (Shadertoy's volume file) | {"grey": 0.5}}: the
  // passes' 3D textures, their texels together at most kMaxVolumeTexels.
  Result<int> volume(const JsonValue& v, const std::string& name) {
    if (auto r = v.checkObject({"file", "grey"}); !r) return r.error();
    if (names.textures.count(name))
      return v.fail("volume name \"{}\" is a texture's too", printable(name));
    Volume made = greyVolume(0.5f);
    if (v.has("file")) {
      auto file = v.at("file").string();
      if (!file) return file.error();
      auto loaded = loadShadertoyVolume(resolvePath(doc, *file));
      if (!loaded) return v.at("file").fail("{}", loaded.error().message);
      made = std::move(*loaded);
    } else if (v.has("grey")) {
      auto grey = v.at("grey").number(0.0f, 1.0f);
      if (!grey) return grey.error();
      made = greyVolume(*grey);
    }
    volumeTexels += uint64_t(made.width) * uint64_t(made.height) * uint64_t(made.depth);
    if (volumeTexels > kMaxVolumeTexels)
      return v.fail("the volumes add up to more than {} texels", kMaxVolumeTexels);
    scene.volumes.push_back(std::move(made));
    return int(scene.volumes.size() - 1);
  }

  // A cube-map pass's "cube": the size of its faces; the last pass, the picture, is none.
  static Result<void> cubePass(const JsonValue& p, bool last, ScreenPass& pass) {
    if (!p.has("cube")) return {};
    auto size = p.at("cube").integer(1, 4096);
    if (!size) return size.error();
    if (last) return p.at("cube").fail("the last pass is the picture: it cannot be a cube map");
    pass.cube = *size;
    return {};
  }

  // A pass's "defines" (["NAME", "NAME VALUE"]: glslViewer's BUFFER_0 ...) and "bind".
  static Result<void> passDefinesAndBindings(const JsonValue& p, ScreenPass& pass) {
    static const std::regex define(R"(^[A-Za-z_]\w*( [^\n]*)?$)");
    if (p.has("defines")) {
      JsonValue d = p.at("defines");
      if (!d.isArray() || d.size() > 64) return d.fail("expected an array of defines");
      for (size_t k = 0; k < d.size(); ++k) {
        auto text = d.at(k).string();
        if (!text) return text.error();
        if (!std::regex_match(*text, define))
          return d.at(k).fail("\"{}\": expected \"NAME\" or \"NAME VALUE\"", printable(*text));
        pass.defines.push_back(*text);
      }
    }
    Material m;
    if (auto r = feedBindings(p, m); !r) return r;
    pass.bind = m.bind;
    return {};
  }

  Result<void> environment(const JsonValue& root) {
    if (auto r = field(root, "ambient", scene.ambient, 0.0f, 1000.0f); !r) return r;
    if (auto r = field(root, "background", scene.background, 0.0f, 1000.0f); !r) return r;
    if (root.has("fur_lag")) {
      auto lag = root.at("fur_lag").number(0.0f, 10.0f);
      if (!lag) return lag.error();
      scene.lagStep = *lag;
    }
    if (root.has("debug_view")) {
      auto d = root.at("debug_view").choice({"shaded", "normals", "tangents", "handedness", "uvs"});
      if (!d) return d.error();
      scene.debugView = parseDebugView(*d);
    }
    if (root.has("mirror_method")) {
      auto m = root.at("mirror_method").choice({"stencil", "texture"});
      if (!m) return m.error();
      scene.mirrorMethod = *m == "stencil" ? MirrorMethod::Stencil : MirrorMethod::Texture;
    }
    if (root.has("output")) {
      JsonValue o = root.at("output");
      auto choice = o.choice({"linear", "display"});
      if (!choice) return choice.error();
      scene.output = *choice == "display" ? Output::Display : Output::Linear;
      // The sky and the built-in techniques write linear light: shown unencoded, too dark.
      if (scene.output == Output::Display) {
        if (root.has("environment")) return o.fail("a scene with a sky writes linear light");
        std::string builtIn;
        traverse(scene.root, [&](const Node& n, const glm::mat4&) {
          if (n.mesh < 0 || !builtIn.empty()) return;
          if (n.material < 0 || scene.materials[size_t(n.material)].technique != Technique::Custom)
            builtIn = n.name;
        });
        if (!builtIn.empty())
          return o.fail(
              "node '{}' draws with a built-in technique, which writes linear light: "
              "\"display\" is for scenes whose every shader encodes its own output",
              builtIn);
      }
    }
    if (!root.has("environment")) return {};
    JsonValue e = root.at("environment");
    if (e.has("file")) {
      if (auto r = e.checkObject({"file", "intensity"}); !r) return r;
      auto path = e.at("file").string();
      if (!path) return path.error();
      auto env = loadEnvironment(resolvePath(doc, *path));
      if (!env) return e.at("file").fail("{}", env.error().message);
      scene.environment = std::move(*env);
    } else {
      static const char* const kKeys[] = {"intensity"};
      auto sky = skyRecipe(e, kKeys);
      if (!sky) return sky.error();
      scene.environment = createSky(*sky);
    }
    float intensity = 1.0f;
    if (auto r = field(e, "intensity", intensity, 0.0f, 1000.0f); !r) return r;
    scene.environment.intensity = intensity;
    return {};
  }
};

}  // namespace

std::string resolvePath(const Doc& doc, const std::string& path) {
  if (path.empty()) return path;
  std::string resolved =
      fs::path(path).is_absolute() ? path : (fs::path(doc.dir) / path).lexically_normal().string();
  if (doc.confine.empty() || within(doc.confine, resolved)) return resolved;
  if (doc.escaped.empty()) doc.escaped = path;
  return (fs::path(doc.confine) / "(outside this folder)" / path).string();  // never read
}

Result<Scene> build(const Doc& doc, const Params& params, std::vector<std::string>& warnings) {
  Scene scene;
  warnings.insert(warnings.end(), doc.warnings.begin(), doc.warnings.end());
  Builder b{doc, params, warnings, scene, {}, {}};
  if (auto r = b.run(); !r) return r.error();
  return scene;
}

}  // namespace shadelab::scene_file
