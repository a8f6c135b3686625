// What writing a scene file keeps while it writes (internal to scenefile/: export.cpp and
// exporter.cpp): the keys of what the nodes use, in the order they first use them.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "builtin/common.h"
#include "scenefile/document.h"
#include "scenefile/recipe_json.h"

namespace shadelab::scene_file {

namespace fs = std::filesystem;

// Unique keys for a table: `wanted`, else wanted.2, wanted.3, ...
inline std::string uniqueKey(std::set<std::string>& taken, const std::string& wanted) {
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
  Result<void> furJson(const Material& m, OrderedJson& out);
  void customJson(const Material& m, OrderedJson& out);
  Result<OrderedJson> node(const Node& n);
  Result<void> tables(OrderedJson& doc);
  OrderedJson uniformValue(const std::string& name, const UniformValue& value);
};

inline OrderedJson Exporter::uniformValue(const std::string& name, const UniformValue& value) {
  if (params.find(name)) {  // an annotated uniform's Param: keep it a Param
    referenced.insert(name);
    return "$" + name;
  }
  return valueJson(value);
}

}  // namespace shadelab::scene_file
