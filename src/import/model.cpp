// Model files as scene subtrees: OBJ and glTF parts, materials and textures; fitting.
#include "import/model.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>

#include "base/file.h"
#include "import/gltf.h"
#include "import/obj.h"
#include "scene/transform.h"

namespace shadelab {

namespace {

// An OBJ's parts as children of one node; its materials give color and texture, and where the
// .mtl has them, specular (Ks, Ns), emission (Ke, map_Ke) and a normal map (`norm`, or a
// `bump` that is one) with its -bm.
Node objNode(Scene& scene, ObjModel& model, const Material& material, int defaultMaterial) {
  std::vector<int> materials;
  for (const ObjMaterial& m : model.materials) {
    Material mat = material;
    mat.color = m.diffuse;
    if (!m.texture.empty())
      mat.texture = scene.addTexture({.name = m.texturePath, .image = m.texture});
    if (m.specular) {
      mat.specular = *m.specular;
      mat.shininess = m.shininess;
    }
    if (!m.normalMap.empty()) {
      mat.normalMap =
          scene.addTexture({.name = m.normalMapPath, .image = m.normalMap, .srgb = false});
      mat.technique = withNormalMap(mat.technique);
      mat.normalStrength = material.normalStrength * m.normalScale;
    }
    mat.emissive = m.emissive;
    if (!m.emissiveMap.empty())
      mat.emissiveMap = scene.addTexture({.name = m.emissiveMapPath, .image = m.emissiveMap});
    materials.push_back(scene.addMaterial(mat));
  }
  Node root{.name = "model"};
  for (ObjPart& part : model.parts) {
    int mat = part.material >= 0 ? materials[size_t(part.material)] : defaultMaterial;
    root.add({.name = part.name, .mesh = scene.addMesh(std::move(part.mesh)), .material = mat});
  }
  return root;
}

// A glTF's node hierarchy as it is; its materials give color, texture, normal map and, by
// phongFromMetallicRoughness, specular and shininess. The scene keeps its own technique,
// except that a Phong or Blinn-Phong surface with a normal map becomes NormalMap (withNormalMap).
Node gltfNode(Scene& scene, GltfModel& model, const Material& material, int defaultMaterial) {
  std::vector<int> textures(model.images.size(), -1);
  auto texture = [&](int image, bool srgb) {
    if (image < 0) return -1;
    if (textures[size_t(image)] < 0)
      textures[size_t(image)] = scene.addTexture({.name = model.imageNames[size_t(image)],
                                                  .image = model.images[size_t(image)],
                                                  .srgb = srgb});
    return textures[size_t(image)];
  };
  std::vector<int> materials;
  for (const GltfMaterial& m : model.materials) {
    Material mat = material;
    if (m.normalImage >= 0) mat.technique = withNormalMap(mat.technique);
    PhongTerms phong = phongFromMetallicRoughness(glm::vec3(m.baseColor), m.metallic, m.roughness,
                                                  mat.technique == Technique::BlinnPhong);
    mat.color = phong.color;
    mat.specular = phong.specular;
    mat.shininess = phong.shininess;
    mat.texture = texture(m.baseColorImage, true);
    mat.emissive = m.emissive;
    mat.emissiveMap = texture(m.emissiveImage, true);
    if (m.normalImage >= 0) {
      mat.normalMap = texture(m.normalImage, false);
      mat.normalStrength = material.normalStrength * m.normalScale;
      mat.normalDecode = NormalDecode::Exact;
      mat.normalGreenDown = false;  // glTF maps are green-up
    }
    materials.push_back(scene.addMaterial(mat));
  }
  std::vector<int> meshes;
  for (Mesh& mesh : model.meshes) meshes.push_back(scene.addMesh(std::move(mesh)));
  std::function<void(Node&)> remap = [&](Node& n) {
    if (n.mesh >= 0) {
      n.mesh = meshes[size_t(n.mesh)];
      n.material = n.material >= 0 ? materials[size_t(n.material)] : defaultMaterial;
    }
    for (Node& child : n.children) remap(child);
  };
  Node root = std::move(model.root);
  remap(root);
  return root;
}

}  // namespace

Result<Node> importModel(Scene& scene, const std::string& path, const Material& material,
                         int defaultMaterial, std::vector<std::string>& warnings,
                         std::vector<std::string>* extensions) {
  std::string ext = fileExtension(path);
  if (ext == "gltf" || ext == "glb") {
    auto gltf = loadGltf(path);
    if (!gltf) return gltf.error();
    warnings.insert(warnings.end(), gltf->warnings.begin(), gltf->warnings.end());
    if (extensions) *extensions = gltf->extensions;
    return gltfNode(scene, *gltf, material, defaultMaterial);
  }
  auto obj = loadObj(path);
  if (!obj) return obj.error();
  warnings.insert(warnings.end(), obj->warnings.begin(), obj->warnings.end());
  return objNode(scene, *obj, material, defaultMaterial);
}

Bounds modelBounds(const Scene& scene, const Node& model) {
  Bounds b{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  traverse(model, [&](const Node& n, const glm::mat4& world) {
    if (n.mesh < 0) return;
    for (const glm::vec3& p : scene.meshes[size_t(n.mesh)].positions) {
      glm::vec3 w(world * glm::vec4(p, 1.0f));
      b.min = glm::min(b.min, w);
      b.max = glm::max(b.max, w);
    }
  });
  return b;
}

Result<void> fitModel(const Scene& scene, Node& model, float size) {
  Bounds b = modelBounds(scene, model);
  float extent = std::max({b.size().x, b.size().y, b.size().z});
  if (!std::isfinite(extent) || !(extent > 0.0f))
    return makeError("the model's extent ({}) cannot be fitted to the scene", extent);
  float fit = size / extent;
  glm::vec3 offset(-b.center().x, -b.min.y, -b.center().z);
  model.local = glm::translate(scale(glm::vec3(fit)), offset) * model.local;
  return {};
}

}  // namespace shadelab
