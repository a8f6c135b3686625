// glTF import's converter from tinygltf's model to shadelab's (internal to import/: it names
// tinygltf's types). gltf.cpp converts nodes, meshes and accessors; gltf_materials.cpp
// materials and textures.
#pragma once

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "import/gltf.h"
#include "import/gltf_container.h"

namespace shadelab::gltf_detail {

class Converter {
 public:
  Converter(const tinygltf::Model& m, std::string name, const GltfLimits& limits)
      : m_(m), name_(std::move(name)), limits_(limits) {}

  Result<GltfModel> run();

 private:
  template <class... A>
  Error fail(fmt::format_string<A...> f, A&&... a) {
    return Error{fmt::format("{}: {}", name_, fmt::format(f, std::forward<A>(a)...))};
  }

  // The texture `index` refers to, as an image index; checks both indices.
  Result<int> textureImage(int index, const std::string& where);

  // emissiveFactor times KHR_materials_emissive_strength, and the emissive texture.
  Result<void> emission(const tinygltf::Material& src, const std::string& where, GltfMaterial& mat);

  // alphaMode: shadelab does not blend. MASK tests baseColorFactor's alpha against alphaCutoff
  // for the whole material; BLEND is tested at 0.5; texture alpha is not read.
  Result<void> alphaTest(const tinygltf::Material& src, const std::string& where,
                         GltfMaterial& mat);

  // A textureInfo's UV set and KHR_texture_transform.
  Result<UvTransform> uvTransform(const tinygltf::ExtensionMap& extensions, int texCoord,
                                  const std::string& where);

  // The UVs the material's meshes get: those of its first texture (base color, normal,
  // emissive); a texture that reads others is drawn with them too, with a warning.
  Result<void> uvChoice(const tinygltf::Material& src, const std::string& where, GltfMaterial& mat);

  Result<void> material(int index);

  // An accessor's elements, checked: type, component type, inside its view and its buffer.
  Result<Elements> accessor(int index, const std::string& what, int type,
                            const std::vector<int>& componentTypes);

  // `rawIntegers`: integer components may be unnormalized (KHR_mesh_quantization's positions and
  // UVs), read as the numbers they are.
  template <int N>
  Result<std::vector<glm::vec<N, float>>> floats(int index, const std::string& what,
                                                 const std::vector<int>& componentTypes,
                                                 bool rawIntegers = false);

  // The primitive's indices, each checked against its n vertices; none: 0, 1, ..., n - 1.
  Result<std::vector<uint32_t>> readIndices(const tinygltf::Primitive& p, const std::string& what,
                                            size_t n);

  // The component types an attribute may have: the core's (glTF 3.7.2.1), and with
  // KHR_mesh_quantization the integer forms it adds.
  std::vector<int> componentTypes(std::string_view attribute) const;

  template <int N>
  Result<std::vector<glm::vec<N, float>>> attribute(int index, const std::string& what,
                                                    std::string_view name);

  // POSITION, NORMAL, the material's UV set through its transform, TANGENT and COLOR_0.
  Result<void> attributes(const tinygltf::Primitive& p, const std::string& what, Mesh& mesh);

  Result<void> primitive(const tinygltf::Primitive& p, const std::string& what, Node& parent,
                         int primIndex);

  Result<glm::mat4> localTransform(const tinygltf::Node& n, const std::string& where);

  Result<Node> node(int index, int depth);

  const tinygltf::Model& m_;
  std::string name_;
  const GltfLimits& limits_;
  GltfModel out_;
  std::vector<int> state_;  // per node: 0 unseen, 1 on the current path, 2 done
  std::set<int> unusable_;  // images warned of: missing or undecodable
  uint64_t totalVertices_ = 0, totalIndices_ = 0;
  bool quantized_ = false;  // the file uses KHR_mesh_quantization
};

}  // namespace shadelab::gltf_detail
