// `shadelab info MODEL`: what an OBJ or glTF file holds, and its warnings, without rendering.
#include <algorithm>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/app.h"
#include "import/model.h"

namespace shadelab {

namespace {

Result<void> info(const std::string& path) {
  Scene scene;
  std::vector<std::string> warnings, extensions;
  int fallback = scene.addMaterial({});
  auto model = importModel(scene, path, {}, fallback, warnings, &extensions);
  if (!model) return model.error();
  int nodes = 0;
  uint64_t triangles = 0, vertices = 0;
  std::set<int> materials;
  traverse(*model, [&](const Node& n, const glm::mat4&) {
    ++nodes;
    if (n.mesh < 0) return;
    triangles += scene.meshes[size_t(n.mesh)].triangleCount();
    vertices += scene.meshes[size_t(n.mesh)].vertexCount();
    if (n.material >= 0 && n.material != fallback) materials.insert(n.material);
  });
  Bounds b = modelBounds(scene, *model);
  fmt::print("{}\n", path);
  fmt::print("  nodes       {}\n", nodes);
  fmt::print("  meshes      {} ({} triangles, {} vertices)\n", scene.meshes.size(), triangles,
             vertices);
  int emissive = 0, normalMapped = 0;
  for (int m : materials) {
    emissive += scene.materials[size_t(m)].emissive != glm::vec3(0.0f);
    normalMapped += scene.materials[size_t(m)].normalMap >= 0;
  }
  size_t colored = size_t(std::count_if(scene.meshes.begin(), scene.meshes.end(),
                                        [](const Mesh& m) { return !m.colors.empty(); }));
  fmt::print("  materials   {} ({} emissive, {} normal-mapped)\n", materials.size(), emissive,
             normalMapped);
  if (colored) fmt::print("  colors      {} of the meshes have vertex colors\n", colored);
  fmt::print("  textures    {} loaded\n", scene.textures.size());
  for (const Texture& t : scene.textures)
    fmt::print("    {} ({}x{}, {} channel{})\n", printable(t.name), t.image.width, t.image.height,
               t.image.channels, t.image.channels == 1 ? "" : "s");
  if (!extensions.empty()) fmt::print("  extensions  {}\n", fmt::join(extensions, ", "));
  fmt::print("  bounds      min ({:.4g}, {:.4g}, {:.4g})  max ({:.4g}, {:.4g}, {:.4g})\n", b.min.x,
             b.min.y, b.min.z, b.max.x, b.max.y, b.max.z);
  fmt::print("  warnings    {}\n", warnings.size());
  for (const std::string& w : warnings) fmt::print("    {}\n", w);
  return {};
}

}  // namespace

int runInfo(const std::string& path) {
  return exitCode(info(path));
}

}  // namespace shadelab
