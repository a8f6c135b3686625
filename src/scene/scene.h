// Scene: plain data that both renderers read — nodes, meshes, materials, textures, lights, camera.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "base/image.h"
#include "scene/camera.h"
#include "scene/mesh.h"
#include "scene/node.h"

namespace shadelab {

struct PointLight {
  glm::vec3 position{0.0f, 10.0f, 0.0f};
  glm::vec3 color{10.0f, 10.0f, 8.0f};  // radiant intensity; irradiance falls off as 1/d^2
  bool enabled = true;
  bool operator==(const PointLight&) const = default;
};

struct Texture {
  std::string name;  // for messages: a file path or "procedural:wood"
  Image8 image;
  bool srgb = true;  // color data: decoded to linear when sampled
  bool operator==(const Texture&) const = default;
};

struct Material {
  std::string shader = "diffuse";  // shaders/<shader>.vert + .frag
  glm::vec3 color{1.0f};           // multiplies the texture (linear)
  int texture = -1;                // index into Scene::textures; -1: white
  bool operator==(const Material&) const = default;
};

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Texture> textures;
  std::vector<Material> materials;
  Node root{.name = "root"};
  std::vector<PointLight> lights;
  Camera camera;
  glm::vec3 background{0.0f};  // linear clear color

  int addMesh(Mesh mesh) { return push(meshes, std::move(mesh)); }
  int addTexture(Texture texture) { return push(textures, std::move(texture)); }
  int addMaterial(Material material) { return push(materials, std::move(material)); }
  bool operator==(const Scene&) const = default;

 private:
  template <class T>
  static int push(std::vector<T>& v, T item) {
    v.push_back(std::move(item));
    return int(v.size()) - 1;
  }
};

}  // namespace shadelab
