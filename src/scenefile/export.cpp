// Writing a scene as a scene file: names for what the nodes use, every value as the loader reads
// it (floats as their shortest round-tripping decimals, transforms exact), then a load to check.
#include "scenefile/export.h"

#include "base/number.h"

#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include <fmt/format.h>

#include "builtin/common.h"
#include "scenefile/document.h"
#include "scenefile/exporter.h"
#include "scenefile/pass_channels.h"
#include "scenefile/recipe_json.h"
#include "scenefile/scene_file.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;
using scene_file::Exporter;
using scene_file::floatJson;
using scene_file::valueJson;
using scene_file::vec3Json;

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

// The screen passes: each one's fragment, channels, defines and bindings.
Result<OrderedJson> passesJson(const Scene& scene, Exporter& e) {
  OrderedJson passes = OrderedJson::array();
  for (const ScreenPass& pass : scene.passes) {
    OrderedJson p = {{"name", pass.name}, {"fragment", e.path(pass.fragment)}};
    OrderedJson channels = OrderedJson::array();
    for (const PassChannel& c : pass.channels) {
      std::string source = c.kind == PassChannel::Kind::Scene         ? "scene"
                           : c.kind == PassChannel::Kind::SceneDepth  ? "scene.depth"
                           : c.kind == PassChannel::Kind::Environment ? "environment"
                           : c.kind == PassChannel::Kind::Keyboard    ? "keyboard"
                           : c.kind == PassChannel::Kind::Volume ? fmt::format("volume{}", c.index)
                           : c.kind == PassChannel::Kind::Pass ? scene.passes[size_t(c.index)].name
                                                               : "";
      if (c.kind == PassChannel::Kind::Texture) {
        auto key = e.texture(c.index);
        if (!key) return key.error();
        source = *key;
      }
      channels.push_back(scene_file::passChannelJson(c, source));
    }
    if (!channels.empty()) p["channels"] = channels;
    if (!pass.defines.empty()) p["defines"] = pass.defines;
    if (!pass.bind.empty()) p["bind"] = pass.bind;
    if (pass.cube > 0) p["cube"] = pass.cube;
    passes.push_back(std::move(p));
  }
  return passes;
}

// The passes' volumes, by the keys their channels are written with: each its file or its grey.
OrderedJson volumesJson(const Scene& scene, const Exporter& e) {
  OrderedJson volumes = OrderedJson::object();
  for (size_t i = 0; i < scene.volumes.size(); ++i) {
    const Volume& v = scene.volumes[i];
    volumes[fmt::format("volume{}", i)] = v.name == "grey"
                                              ? OrderedJson{{"grey", floatJson(v.grey)}}
                                              : OrderedJson{{"file", e.path(v.name)}};
  }
  return volumes;
}

}  // namespace

Result<std::string> exportScene(const SceneSpec& spec, const Params& params, float t,
                                const std::string& outputPath, std::vector<std::string>& warnings) {
  // With a motion the file says, the scene at rest (as built); else posed at t.
  OrderedJson motion;
  if (!spec.motion.empty()) motion = OrderedJson::parse(spec.motion);
  auto built =
      spec.motion.empty() ? buildScene(spec, params, t, warnings) : spec.build(params, warnings);
  if (!built) return built.error();
  const Scene& scene = *built;
  std::error_code ec;
  fs::path out = fs::absolute(outputPath, ec);
  Exporter e{.scene = scene, .params = params, .dir = out.parent_path(), .warnings = warnings};

  OrderedJson doc;
  doc["shadelab"] = 1;
  doc["description"] = spec.description;
  doc["params"] = OrderedJson::array();
  cameraAndLights(params, doc);
  if (auto r = settings(scene, e, doc); !r) return r.error();
  OrderedJson nodes = OrderedJson::array();
  for (const Node& n : scene.root.children) {
    auto j = e.node(n);
    if (!j) return j.error();
    nodes.push_back(std::move(*j));
  }
  auto passes = passesJson(scene, e);
  if (!passes) return passes.error();
  if (auto r = e.tables(doc); !r) return r.error();
  if (!nodes.empty() || passes->empty()) doc["nodes"] = nodes;
  if (!passes->empty()) doc["passes"] = *passes;
  if (!scene.volumes.empty()) doc["volumes"] = volumesJson(scene, e);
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
