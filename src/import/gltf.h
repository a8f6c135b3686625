// glTF 2.0 import (.gltf with .bin files or data: URIs, and .glb) through tinygltf, with every
// index, accessor, count and number checked by us: tinygltf trusts the file.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "base/error.h"
#include "base/image.h"
#include "scene/mesh.h"
#include "scene/node.h"
#include "scene/scene.h"

namespace shadelab {

// The UV set a texture reads (TEXCOORD_n) and KHR_texture_transform's matrix on it.
struct UvTransform {
  int set = 0;
  glm::mat3 matrix{1.0f};  // uv' = (matrix * vec3(uv, 1)).xy
  bool operator==(const UvTransform&) const = default;
};
// KHR_texture_transform: translation * rotation * scale, the rotation as its implementations
// (three.js, Babylon.js, the sample viewer) and its README's example define it: u' = cos r u +
// sin r v, v' = -sin r u + cos r v (counter-clockwise with v running down the image).
glm::mat3 textureTransform(glm::vec2 offset, float rotation, glm::vec2 scale);

// What a glTF material says, with its textures decoded.
struct GltfMaterial {
  std::string name;
  glm::vec4 baseColor{1.0f};  // baseColorFactor (linear); multiplies the texture
  float metallic = 1.0f;      // factor times the mean of the metallicRoughness map's B channel
  float roughness = 1.0f;     // factor times the mean of its G channel
  int baseColorImage = -1;    // GltfModel::images (sRGB color); -1: none
  int normalImage = -1;       // GltfModel::images (linear, tangent space, green up); -1: none
  float normalScale = 1.0f;   // normalTexture.scale
  glm::vec3 emissive{0.0f};   // emissiveFactor times KHR_materials_emissive_strength (linear)
  int emissiveImage = -1;     // GltfModel::images (sRGB color); -1: none
  // The UVs the material's textures read, baked into its meshes' UVs: the base color
  // texture's, else the normal map's, else the emissive one's (a warning where they differ).
  UvTransform uv;
  // alphaMode MASK (and BLEND, which shadelab does not do: alpha-tested at 0.5) with a
  // baseColorFactor alpha below the cutoff: its primitives are left out (a warning says so).
  bool cutOut = false;
};

struct GltfModel {
  // One per triangle primitive, with normals, UVs (the material's UvTransform applied) and
  // tangents; COLOR_0 as `colors`.
  std::vector<Mesh> meshes;
  std::vector<int> meshMaterial;  // per mesh: GltfModel::materials, -1 for the default
  std::vector<GltfMaterial> materials;
  std::vector<Image8> images;           // decoded; those no material uses stay empty
  std::vector<std::string> imageNames;  // "file.gltf: image 2 (albedo.png)"
  // The scene's node hierarchy: each glTF node a Node with its local transform; its mesh's
  // primitives are children with `mesh` = GltfModel::meshes, `material` = GltfModel::materials.
  Node root;
  std::vector<std::string> warnings;    // e.g. point or line primitives skipped
  std::vector<std::string> extensions;  // extensionsUsed, as the file lists them
};

// Caps checked before anything is allocated.
struct GltfLimits {
  uint64_t maxFileBytes = uint64_t(1) << 30;  // the .gltf/.glb and each .bin or image file
  uint64_t maxVertices = uint64_t(1) << 25;   // over all primitives
  uint64_t maxIndices = uint64_t(3) << 25;
  int maxNodes = 100000;
  int maxJsonDepth = 64;  // nesting of the JSON document
};

// Fails with one line "file: where (accessor 3, node 7, ...): what, expected what" on a missing
// or unreadable file (.bin, image), broken JSON or GLB container, an index out of range, an
// accessor outside its buffer view or a view outside its buffer, a wrong type for an
// attribute, non-finite numbers, a node that is its own ancestor or has two parents, no scene,
// or no triangles at all.
Result<GltfModel> loadGltf(const std::string& path, const GltfLimits& limits = {});
// `bytes` is a .gltf (JSON) or .glb; relative URIs resolve against `baseDir`.
Result<GltfModel> parseGltf(std::span<const uint8_t> bytes, const std::string& name,
                            const std::string& baseDir, const GltfLimits& limits = {});

// The documented rule (docs/shading.md) from metallic-roughness to our Phong material:
// diffuse = baseColor * (1 - metallic); specular = mix(0.04, baseColor, metallic);
// the Blinn-Phong exponent of the same lobe width, 2 / roughness^4 - 2 (clamped to 1..2048),
// and a quarter of it under the Phong model, whose (R.V) lobe is about four times as wide.
struct PhongTerms {
  glm::vec3 color, specular;
  float shininess;
};
PhongTerms phongFromMetallicRoughness(glm::vec3 baseColor, float metallic, float roughness,
                                      bool blinnPhong);

}  // namespace shadelab
