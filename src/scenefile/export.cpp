// Writing a scene as a scene file: names for what the nodes use, every value as the loader reads
// it (floats as their shortest round-tripping decimals, transforms exact), then a load to check.
#include "scenefile/export.h"

#include "base/number.h"

#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include <fmt/format.h>

#include "demos/common.h"
#include "scenefile/document.h"
#include "scenefile/recipes.h"
#include "scenefile/scene_file.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;
using scene_file::floatJson;
using scene_file::vec3Json;

// Unique keys for a table: `wanted`, else wanted.2, wanted.3, ...
std::string uniqueKey(std::set<std::string>& taken, const std::string& wanted) {
  std::string key = wanted.empty() ? "unnamed" : wanted;
  for (int n = 2; !taken.insert(key).second; ++n) key = fmt::format("{}.{}", wanted, n);
  return key;
}

// A Param's or uniform's value as the file writes it.
template <class Variant>
OrderedJson valueJson(const Variant& value) {
  return std::visit(
      [](const auto& x) -> OrderedJson {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, float>)
          return floatJson(x);
        else if constexpr (std::is_same_v<T, glm::vec3>)
          return vec3Json(x);
        else
          return x;
      },
      value);
}

struct Exporter {
  const Scene& scene;
  const Params& params;
  fs::path dir;  // the output's folder
  std::vector<std::string>& warnings;
  // Scene index -> key, and the indices in the order the nodes first use them (the tables'
  // order, so that a file written from a written file comes out the same).
  std::map<int, std::string> meshes, materials, textures;
  std::vector<int> meshOrder, materialOrder, textureOrder;
  std::set<std::string> meshKeys, materialKeys, textureKeys, nodeNames;
  std::set<std::string> referenced;  // Params the file refers to as "$name"

  std::string path(const std::string& p) const {
    std::error_code ec;
    fs::path absolute = fs::absolute(p, ec);
    fs::path rel = ec ? fs::path() : fs::relative(absolute, dir, ec);
    return ec || rel.empty() ? absolute.string() : rel.generic_string();
  }

  Result<std::string> texture(int index) {
    if (auto it = textures.find(index); it != textures.end()) return it->second;
    const Texture& t = scene.textures[size_t(index)];
    if (std::holds_alternative<std::monostate>(t.recipe))
      return makeError(
          "texture \"{}\" was not made from a file or a recipe (a model's own?); "
          "export writes files and procedural textures only",
          t.name);
    std::string name = t.name.starts_with("procedural:") ? t.name.substr(11) : t.name;
    if (std::holds_alternative<ImageFileDesc>(t.recipe)) name = fs::path(t.name).stem().string();
    textureOrder.push_back(index);
    return textures[index] = uniqueKey(textureKeys, name);
  }

  Result<std::string> mesh(const Node& node) {
    if (auto it = meshes.find(node.mesh); it != meshes.end()) return it->second;
    if (std::holds_alternative<std::monostate>(scene.meshes[size_t(node.mesh)].recipe))
      return makeError(
          "node \"{}\": its mesh comes from a model file; export writes built-in shapes only "
          "(name the model in the written file as a node's \"model\")",
          node.name);
    meshOrder.push_back(node.mesh);
    return meshes[node.mesh] = uniqueKey(meshKeys, node.name);
  }

  Result<OrderedJson> material(const Material& m);
  Result<OrderedJson> node(const Node& n);
  Result<void> tables(OrderedJson& doc);
  OrderedJson uniformValue(const std::string& name, const UniformValue& value);
};

OrderedJson Exporter::uniformValue(const std::string& name, const UniformValue& value) {
  if (params.find(name)) {  // an annotated uniform's Param: keep it a Param
    referenced.insert(name);
    return "$" + name;
  }
  return valueJson(value);
}

Result<OrderedJson> Exporter::material(const Material& m) {
  const Material d;
  OrderedJson out;
  out["technique"] = std::string(techniqueName(m.technique));
  auto vec = [&](const char* key, glm::vec3 v, glm::vec3 def) {
    if (v != def) out[key] = vec3Json(v);
  };
  auto num = [&](const char* key, float v, float def) {
    if (v != def) out[key] = floatJson(v);
  };
  auto tex = [&](const char* key, int index) -> Result<void> {
    if (index < 0) return {};
    auto name = texture(index);
    if (!name) return name.error();
    out[key] = *name;
    return {};
  };
  vec("color", m.color, d.color);
  if (auto r = tex("texture", m.texture); !r) return r.error();
  vec("specular", m.specular, d.specular);
  num("shininess", m.shininess, d.shininess);
  num("reflectivity", m.reflectivity, d.reflectivity);
  if (m.fresnel != d.fresnel) out["fresnel"] = m.fresnel;
  if (m.cullBackFaces != d.cullBackFaces) out["cull_back_faces"] = m.cullBackFaces;
  num("glossiness", m.glossiness, d.glossiness);
  num("transmission", m.transmission, d.transmission);
  num("ior", m.ior, d.ior);
  if (auto r = tex("normal_map", m.normalMap); !r) return r.error();
  if (m.normalDecode != d.normalDecode) out["normal_decode"] = "slide47";
  if (m.normalGreenDown != d.normalGreenDown) out["normal_green"] = "directx";
  num("normal_strength", m.normalStrength, d.normalStrength);
  vec("emissive", m.emissive, d.emissive);
  if (auto r = tex("emissive_map", m.emissiveMap); !r) return r.error();
  if (m.technique == Technique::Fur) {
    const Fur& f = m.fur;
    OrderedJson fur;
    fur["shells"] = f.shells;
    fur["length"] = floatJson(f.length);
    if (f.strands >= 0) {
      auto name = texture(f.strands);
      if (!name) return name.error();
      fur["strands"] = *name;
    }
    fur["strand_scale"] = floatJson(f.strandScale);
    fur["root_shade"] = floatJson(f.rootShade);
    fur["gravity"] = vec3Json(f.gravity);
    fur["lag_shells"] = f.lagShells;
    out["fur"] = fur;
    if (!m.fragmentShader.empty()) {  // shaders of its own (the fur exercise)
      if (!m.vertexShader.empty()) out["vertex"] = path(m.vertexShader);
      out["fragment"] = path(m.fragmentShader);
    }
  }
  if (m.technique == Technique::Custom) {
    // The built-in vertex stage is what a file without "vertex" gets.
    if (m.vertexShader != kCustomVertexShader && m.vertexShader != kSurfaceVertexShader)
      out["vertex"] = path(m.vertexShader);
    out["fragment"] = path(m.fragmentShader);
    if (m.traceAs != Technique::Custom) out["trace_as"] = std::string(techniqueName(m.traceAs));
    OrderedJson uniforms = OrderedJson::object();
    for (const auto& [name, value] : m.uniforms) uniforms[name] = uniformValue(name, value);
    if (!uniforms.empty()) out["uniforms"] = uniforms;
    for (auto [key, map] : {std::pair{"bind", &m.bind}, std::pair{"attributes", &m.attributes}}) {
      OrderedJson o = OrderedJson::object();
      for (const auto& [name, feed] : *map) {
        float number = 0.0f;
        if (parseFloatExact(feed, number))
          o[name] = number;
        else
          o[name] = feed;
      }
      if (!o.empty()) out[key] = o;
    }
  }
  return out;
}

// The node's local transform as the loader composes it: nothing, translate (and scale), or the
// 16 numbers of "matrix".
void writeTransform(const glm::mat4& local, OrderedJson& out) {
  glm::vec3 t(local[3]), s(local[0][0], local[1][1], local[2][2]);
  if (scene_file::composeTransform(t, glm::vec3(0.0f), s) == local) {
    if (t != glm::vec3(0.0f)) out["translate"] = vec3Json(t);
    if (s != glm::vec3(1.0f))
      out["scale"] = s.x == s.y && s.y == s.z ? floatJson(s.x) : OrderedJson(vec3Json(s));
    return;
  }
  OrderedJson m = OrderedJson::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m.push_back(floatJson(local[c][r]));
  out["matrix"] = m;
}

Result<OrderedJson> Exporter::node(const Node& n) {
  OrderedJson out;
  std::string name = n.name.empty() ? "node" : n.name;
  if (nodeNames.count(name)) {
    std::string renamed = uniqueKey(nodeNames, name);
    warnings.push_back(
        fmt::format("export: a second node named \"{}\" is written as \"{}\"", name, renamed));
    name = renamed;
  }
  nodeNames.insert(name);
  out["name"] = name;
  writeTransform(n.local, out);
  if (n.mesh >= 0) {
    auto key = mesh(n);
    if (!key) return key.error();
    out["mesh"] = *key;
  }
  if (n.material >= 0) {
    if (!materials.count(n.material)) {
      materialOrder.push_back(n.material);
      materials[n.material] = uniqueKey(materialKeys, name);
    }
    out["material"] = materials[n.material];
  }
  if (!n.children.empty()) {
    OrderedJson children = OrderedJson::array();
    for (const Node& child : n.children) {
      auto c = node(child);
      if (!c) return c.error();
      children.push_back(std::move(*c));
    }
    out["children"] = children;
  }
  return out;
}

// Materials, then the textures they name, then meshes (after the nodes named them all).
Result<void> Exporter::tables(OrderedJson& doc) {
  OrderedJson mats = OrderedJson::object();
  for (int index : materialOrder) {
    auto m = material(scene.materials[size_t(index)]);
    if (!m) return m.error();
    mats[materials[index]] = std::move(*m);
  }
  OrderedJson texs = OrderedJson::object();
  for (int index : textureOrder) {
    const std::string& key = textures[index];
    const Texture& t = scene.textures[size_t(index)];
    OrderedJson j =
        scene_file::writeTextureRecipe(t.recipe, [&](const std::string& p) { return path(p); });
    if (t.srgb != Texture{}.srgb) j["srgb"] = t.srgb;
    if (t.anisotropy != Texture{}.anisotropy) j["anisotropy"] = floatJson(t.anisotropy);
    texs[key] = j;
  }
  OrderedJson shapes = OrderedJson::object();
  for (int index : meshOrder)
    shapes[meshes[index]] = scene_file::writeMeshRecipe(scene.meshes[size_t(index)].recipe);
  if (!texs.empty()) doc["textures"] = texs;
  doc["materials"] = mats;
  doc["meshes"] = shapes;
  return {};
}

OrderedJson declaredParam(const Param& p) {
  OrderedJson out;
  out["name"] = p.name;
  out["type"] = paramTypeName(p.type);
  out["default"] = valueJson(p.value);
  if (p.type == ParamType::Int || p.type == ParamType::Float || p.type == ParamType::Vec3 ||
      p.type == ParamType::Color) {
    out["min"] = floatJson(p.min);
    out["max"] = floatJson(p.max);
  }
  if (p.type == ParamType::Choice) out["choices"] = p.choices;
  if (!p.description.empty()) out["description"] = p.description;
  return out;
}

// Every "$name" in `j`.
void collectReferences(const OrderedJson& j, std::set<std::string>& out) {
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s.size() > 1 && s[0] == '$') out.insert(s.substr(1));
  }
  if (j.is_structured())
    for (const auto& item : j) collectReferences(item, out);
}

void cameraAndLights(const Params& p, OrderedJson& doc) {
  OrderedJson camera;
  camera["eye"] = vec3Json(p.get(kCameraEye));
  camera["target"] = vec3Json(p.get(kCameraTarget));
  camera["up"] = vec3Json(p.get(kCameraUp));
  camera["fov"] = floatJson(p.get(kCameraFov));
  doc["camera"] = camera;
  doc["exposure"] = floatJson(p.get(kExposure));
  if (p.get(kShadows)) doc["shadows"] = true;
  const ShadowSettings d;
  OrderedJson map = OrderedJson::object();
  if (p.get(kShadowSize) != d.mapSize) map["size"] = p.get(kShadowSize);
  if (p.get(kShadowBias) != d.bias) map["bias"] = floatJson(p.get(kShadowBias));
  if (p.get(kShadowNormalOffset) != d.normalOffset)
    map["normal_offset"] = floatJson(p.get(kShadowNormalOffset));
  if (p.get(kShadowPcf) != d.pcf) map["pcf"] = p.get(kShadowPcf);
  if (p.get(kShadowSamples) != d.areaSamples) map["samples"] = p.get(kShadowSamples);
  if (!map.empty()) doc["shadow_map"] = map;
  OrderedJson lights = OrderedJson::array();
  for (int i = 0; i < kMaxLights && p.has(lightKeys(i).pos); ++i) {
    const LightKeys& k = lightKeys(i);
    OrderedJson l;
    l["position"] = vec3Json(p.get(k.pos));
    l["color"] = vec3Json(p.get(k.color));
    // A file's light without "specular" has its color's.
    if (p.has(k.specular) && p.get(k.specular) != p.get(k.color))
      l["specular"] = vec3Json(p.get(k.specular));
    if (!p.get(k.on)) l["on"] = false;
    const Light d;
    if (p.get(k.type) != kLightTypeNames[int(d.type)]) l["type"] = p.get(k.type);
    if (p.get(k.direction) != d.direction) l["direction"] = vec3Json(p.get(k.direction));
    if (p.get(k.angle) != d.angle) l["angle"] = floatJson(p.get(k.angle));
    if (p.get(k.softness) != d.softness) l["softness"] = floatJson(p.get(k.softness));
    if (p.get(k.radius) != d.radius) l["radius"] = floatJson(p.get(k.radius));
    lights.push_back(l);
  }
  doc["lights"] = lights;
}

Result<void> settings(const Scene& scene, const Exporter& e, OrderedJson& doc) {
  if (scene.ambient != glm::vec3(0.0f)) doc["ambient"] = vec3Json(scene.ambient);
  if (scene.background != glm::vec3(0.0f)) doc["background"] = vec3Json(scene.background);
  const Environment& env = scene.environment;
  if (!env.empty()) {
    OrderedJson sky;
    if (const auto* desc = std::get_if<SkyDesc>(&env.recipe))
      sky = scene_file::writeSkyRecipe(*desc);
    else if (const auto* file = std::get_if<SkyFileDesc>(&env.recipe))
      sky["file"] = e.path(file->spec);
    else
      return makeError("the sky \"{}\" was not made from files or the procedural sky", env.name);
    if (env.intensity != 1.0f) sky["intensity"] = floatJson(env.intensity);
    doc["environment"] = sky;
  }
  if (scene.debugView != DebugView::Shaded) doc["debug_view"] = debugViewName(scene.debugView);
  if (scene.mirrorMethod != MirrorMethod::Stencil) doc["mirror_method"] = "texture";
  if (scene.output == Output::Display) doc["output"] = "display";
  if (scene.lagStep != 0.0f) doc["fur_lag"] = floatJson(scene.lagStep);
  return {};
}

}  // namespace

Result<std::string> exportScene(const Demo& demo, const Params& params, float t,
                                const std::string& outputPath, std::vector<std::string>& warnings) {
  // With a motion the file says, the scene at rest (as built); else posed at t.
  OrderedJson motion;
  if (!demo.motion.empty()) motion = OrderedJson::parse(demo.motion);
  auto built =
      demo.motion.empty() ? buildDemo(demo, params, t, warnings) : demo.build(params, warnings);
  if (!built) return built.error();
  const Scene& scene = *built;
  std::error_code ec;
  fs::path out = fs::absolute(outputPath, ec);
  Exporter e{.scene = scene, .params = params, .dir = out.parent_path(), .warnings = warnings};

  OrderedJson doc;
  doc["shadelab"] = 1;
  doc["description"] = demo.description;
  doc["params"] = OrderedJson::array();
  cameraAndLights(params, doc);
  if (auto r = settings(scene, e, doc); !r) return r.error();
  OrderedJson nodes = OrderedJson::array();
  for (const Node& n : scene.root.children) {
    auto j = e.node(n);
    if (!j) return j.error();
    nodes.push_back(std::move(*j));
  }
  OrderedJson passes = OrderedJson::array();
  for (const ScreenPass& pass : scene.passes) {
    OrderedJson p = {{"name", pass.name}, {"fragment", e.path(pass.fragment)}};
    OrderedJson channels = OrderedJson::array();
    for (const PassChannel& c : pass.channels) {
      if (c.kind == PassChannel::Kind::Scene) {
        channels.push_back("scene");
      } else if (c.kind == PassChannel::Kind::SceneDepth) {
        channels.push_back("scene.depth");
      } else if (c.kind == PassChannel::Kind::Pass) {
        channels.push_back(scene.passes[size_t(c.index)].name);
      } else {
        auto key = e.texture(c.index);
        if (!key) return key.error();
        channels.push_back(*key);
      }
    }
    if (!channels.empty()) p["channels"] = channels;
    if (!pass.defines.empty()) p["defines"] = pass.defines;
    if (!pass.bind.empty()) p["bind"] = pass.bind;
    passes.push_back(std::move(p));
  }
  if (auto r = e.tables(doc); !r) return r.error();
  if (!nodes.empty() || passes.empty()) doc["nodes"] = nodes;
  if (!passes.empty()) doc["passes"] = passes;
  if (!motion.is_null()) {
    doc["animation"] = motion;
    collectReferences(motion, e.referenced);
  }
  for (const std::string& name : e.referenced) {
    const Param* p = params.find(name);
    if (!p) return makeError("the animation names Param \"{}\", which the scene lacks", name);
    doc["params"].push_back(declaredParam(*p));
  }
  if (doc["params"].empty()) doc.erase("params");
  std::string text = prettyJson(doc) + "\n";
  if (auto check = parseSceneFile(text, outputPath); !check)
    return makeError("the written scene does not load back: {}", check.error().message);
  return text;
}

}  // namespace shadelab
