// glTF import: our own checks of the container, the JSON's depth and every file's size first;
// tinygltf parses; then every index, accessor and number is checked again as it is used.
#include "scene/gltf.h"
#include "scene/gltf_container.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/quaternion.hpp>

#include "base/file.h"
#include "base/image_io.h"

namespace shadelab {

namespace {

using namespace gltf_detail;
namespace fs = std::filesystem;

// What the file may leave out, made: normals, UVs and tangents; given ones made unit length.
void completeMesh(Mesh& mesh) {
  if (mesh.normals.empty()) computeNormals(mesh);
  for (glm::vec3& v : mesh.normals) {
    float len = glm::length(v);
    v = len > 1e-20f ? v / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  if (mesh.uvs.empty()) mesh.uvs.assign(mesh.positions.size(), glm::vec2(0.0f));
  if (mesh.tangents.empty()) {
    computeTangents(mesh);
  } else {
    for (glm::vec4& t : mesh.tangents) {
      glm::vec3 xyz(t);
      float len = glm::length(xyz);
      t = glm::vec4(len > 1e-20f ? xyz / len : glm::vec3(1.0f, 0.0f, 0.0f),
                    t.w < 0.0f ? -1.0f : 1.0f);
    }
  }
}

// A strip's or fan's triangles as a list (glTF 2.0, 3.7.2.1: strip triangle i is v[i],
// v[i + 1 + i % 2], v[i + 2 - i % 2]; fan triangle i is v[i + 1], v[i + 2], v[0]). Triangles with
// a repeated vertex (a strip's restarts) are left out.
std::vector<uint32_t> triangleList(const std::vector<uint32_t>& v, bool strip) {
  std::vector<uint32_t> out;
  for (size_t i = 0; i + 2 < v.size(); ++i) {
    uint32_t a = strip ? v[i] : v[i + 1], b = strip ? v[i + 1 + i % 2] : v[i + 2],
             c = strip ? v[i + 2 - i % 2] : v[0];
    if (a != b && b != c && a != c) out.insert(out.end(), {a, b, c});
  }
  return out;
}

class Converter {
 public:
  Converter(const tinygltf::Model& m, std::string name, const GltfLimits& limits)
      : m_(m), name_(std::move(name)), limits_(limits) {}

  Result<GltfModel> run() {
    if (m_.scenes.empty()) return fail("the file has no scene, expected at least one");
    int sceneIndex = m_.defaultScene < 0 ? 0 : m_.defaultScene;
    if (size_t(sceneIndex) >= m_.scenes.size())
      return fail("scene {} is the default, but there are {} scenes", sceneIndex, m_.scenes.size());
    if (m_.nodes.size() > size_t(limits_.maxNodes))
      return fail("{} nodes, more than the {} allowed", m_.nodes.size(), limits_.maxNodes);
    out_.imageNames.resize(m_.images.size());
    out_.images.resize(m_.images.size());
    for (size_t i = 0; i < m_.images.size(); ++i)
      out_.imageNames[i] =
          fmt::format("{}: image {}{}", name_, i,
                      m_.images[i].uri.empty() || m_.images[i].uri.starts_with("data:")
                          ? ""
                          : fmt::format(" ({})", printable(m_.images[i].uri)));
    for (size_t i = 0; i < m_.materials.size(); ++i)
      if (auto r = material(int(i)); !r) return r.error();
    state_.assign(m_.nodes.size(), 0);
    out_.root.name = fs::path(name_).stem().string();
    out_.extensions = m_.extensionsUsed;
    for (int n : m_.scenes[size_t(sceneIndex)].nodes) {
      auto child = node(n, 0);
      if (!child) return child.error();
      out_.root.add(std::move(*child));
    }
    if (out_.meshes.empty())
      return fail("scene {} has no triangles to draw (no mesh with a triangle primitive)",
                  sceneIndex);
    return std::move(out_);
  }

 private:
  template <class... A>
  Error fail(fmt::format_string<A...> f, A&&... a) {
    return Error{fmt::format("{}: {}", name_, fmt::format(f, std::forward<A>(a)...))};
  }

  // The texture `index` refers to, as an image index; checks both indices.
  Result<int> textureImage(int index, const std::string& where) {
    if (index < 0) return -1;
    if (size_t(index) >= m_.textures.size())
      return fail("{}: texture {} does not exist (the file has {})", where, index,
                  m_.textures.size());
    int source = m_.textures[size_t(index)].source;
    if (source < 0 || size_t(source) >= m_.images.size())
      return fail("{}: texture {} uses image {}, but the file has {} images", where, index, source,
                  m_.images.size());
    if (unusable_.count(source)) return -1;
    if (out_.images[size_t(source)].empty()) {
      // A missing or undecodable image is a warning: the material keeps its factors.
      const tinygltf::Image& image = m_.images[size_t(source)];
      std::string problem = "has no data (a missing or unreadable file)";
      if (!image.image.empty()) {
        auto decoded = decodeImage8(image.image, out_.imageNames[size_t(source)]);
        if (decoded) {
          out_.images[size_t(source)] = std::move(*decoded);
          return source;
        }
        problem = decoded.error().message;
      }
      unusable_.insert(source);
      out_.warnings.push_back(fmt::format("{}: image {}{} {}; drawn without it", name_, source,
                                          image.uri.empty() || image.uri.starts_with("data:")
                                              ? ""
                                              : fmt::format(" ('{}')", printable(image.uri)),
                                          problem));
      return -1;
    }
    return source;
  }

  Result<void> material(int index) {
    const tinygltf::Material& src = m_.materials[size_t(index)];
    std::string where = fmt::format("material {}", index);
    const auto& pbr = src.pbrMetallicRoughness;
    GltfMaterial mat{.name = src.name};
    if (pbr.baseColorFactor.size() != 4 || !finite(pbr.baseColorFactor))
      return fail("{}: baseColorFactor must be 4 finite numbers", where);
    if (!finiteFloat(pbr.metallicFactor) || !finiteFloat(pbr.roughnessFactor) ||
        !finiteFloat(src.normalTexture.scale))
      return fail("{}: metallicFactor, roughnessFactor and normalTexture.scale must be finite",
                  where);
    mat.baseColor = glm::clamp(glm::vec4(glm::make_vec4(pbr.baseColorFactor.data())), 0.0f, 1.0f);
    mat.metallic = std::clamp(float(pbr.metallicFactor), 0.0f, 1.0f);
    mat.roughness = std::clamp(float(pbr.roughnessFactor), 0.0f, 1.0f);
    mat.normalScale = float(src.normalTexture.scale);
    auto base = textureImage(pbr.baseColorTexture.index, where + " baseColorTexture");
    if (!base) return base.error();
    mat.baseColorImage = *base;
    auto normal = textureImage(src.normalTexture.index, where + " normalTexture");
    if (!normal) return normal.error();
    mat.normalImage = *normal;
    for (auto [texCoord, what] : {std::pair{pbr.baseColorTexture.texCoord, "baseColorTexture"},
                                  std::pair{src.normalTexture.texCoord, "normalTexture"}})
      if (texCoord != 0)
        out_.warnings.push_back(fmt::format("{}: {} {} uses TEXCOORD_{}; TEXCOORD_0 is used", name_,
                                            where, what, texCoord));
    // The metallic-roughness map: its mean scales the factors (our material has no such map).
    auto mr = textureImage(pbr.metallicRoughnessTexture.index, where + " metallicRoughnessTexture");
    if (!mr) return mr.error();
    if (*mr >= 0) {
      const Image8& map = out_.images[size_t(*mr)];
      double g = 0, b = 0;
      size_t n = size_t(map.width) * size_t(map.height);
      int gc = std::min(1, map.channels - 1), bc = std::min(2, map.channels - 1);
      for (size_t i = 0; i < n; ++i) {
        g += map.pixels[i * size_t(map.channels) + size_t(gc)];
        b += map.pixels[i * size_t(map.channels) + size_t(bc)];
      }
      mat.roughness *= float(g / (255.0 * double(n)));
      mat.metallic *= float(b / (255.0 * double(n)));
    }
    out_.materials.push_back(mat);
    return {};
  }

  // An accessor's elements, checked: type, component type, inside its view and its buffer.
  Result<Elements> accessor(int index, const std::string& what, int type,
                            std::initializer_list<int> componentTypes) {
    if (index < 0 || size_t(index) >= m_.accessors.size())
      return fail("{}: accessor {} does not exist (the file has {})", what, index,
                  m_.accessors.size());
    const tinygltf::Accessor& a = m_.accessors[size_t(index)];
    std::string where = fmt::format("accessor {} ({})", index, what);
    if (a.sparse.isSparse) return fail("{}: sparse accessors are not supported", where);
    if (a.type != type)
      return fail(
          "{}: type {}, expected {}", where, typeComponents(a.type) ? a.type : -1,
          typeComponents(type) == 1 ? "SCALAR" : fmt::format("VEC{}", typeComponents(type)));
    if (std::find(componentTypes.begin(), componentTypes.end(), a.componentType) ==
        componentTypes.end()) {
      std::string expected;
      for (int c : componentTypes)
        expected += (expected.empty() ? "" : " or ") + std::string(componentName(c));
      return fail("{}: component type {}, expected {}", where, componentName(a.componentType),
                  expected);
    }
    if (a.bufferView < 0 || size_t(a.bufferView) >= m_.bufferViews.size())
      return fail("{}: buffer view {} does not exist (the file has {})", where, a.bufferView,
                  m_.bufferViews.size());
    const tinygltf::BufferView& v = m_.bufferViews[size_t(a.bufferView)];
    if (v.buffer < 0 || size_t(v.buffer) >= m_.buffers.size())
      return fail("{}: buffer view {} uses buffer {}, but the file has {}", where, a.bufferView,
                  v.buffer, m_.buffers.size());
    const std::vector<unsigned char>& buffer = m_.buffers[size_t(v.buffer)].data;
    if (v.byteOffset > buffer.size() || v.byteLength > buffer.size() - v.byteOffset)
      return fail("{}: buffer view {} ({} bytes at {}) runs past buffer {} ({} bytes)", where,
                  a.bufferView, v.byteLength, v.byteOffset, v.buffer, buffer.size());
    Elements e{.count = a.count,
               .components = typeComponents(type),
               .componentType = a.componentType,
               .normalized = a.normalized};
    size_t elementBytes = size_t(e.components) * size_t(componentBytes(a.componentType));
    e.stride = v.byteStride ? v.byteStride : elementBytes;
    if (e.stride < elementBytes)
      return fail("{}: byteStride {} is less than an element's {} bytes", where, e.stride,
                  elementBytes);
    if (a.count > limits_.maxIndices)
      return fail("{}: count {}, more than the {} allowed", where, a.count, limits_.maxIndices);
    if (a.count > 0) {
      uint64_t end = uint64_t(a.byteOffset) + uint64_t(e.stride) * (a.count - 1) + elementBytes;
      if (a.byteOffset > v.byteLength || end > v.byteLength)
        return fail("{}: {} elements at byte {} need {} bytes; buffer view {} has {}", where,
                    a.count, a.byteOffset, end, a.bufferView, v.byteLength);
    }
    e.data = buffer.data() + v.byteOffset + a.byteOffset;
    return e;
  }

  template <int N>
  Result<std::vector<glm::vec<N, float>>> floats(int index, const std::string& what,
                                                 std::initializer_list<int> componentTypes) {
    static constexpr int kTypes[] = {0, TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2,
                                     TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4};
    auto e = accessor(index, what, kTypes[N], componentTypes);
    if (!e) return e.error();
    if (e->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !e->normalized)
      return fail("accessor {} ({}): integer components must be normalized", index, what);
    if (e->count > limits_.maxVertices - totalVertices_)
      return fail("accessor {} ({}): {} vertices, more than the {} allowed in all", index, what,
                  e->count, limits_.maxVertices);
    std::vector<glm::vec<N, float>> out(e->count);
    for (size_t i = 0; i < e->count; ++i)
      for (int c = 0; c < N; ++c) {
        float f = component(*e, i, c);
        if (!std::isfinite(f))
          return fail("accessor {} ({}): element {} is not a finite number", index, what, i);
        out[i][c] = f;
      }
    return out;
  }

  // The primitive's indices, each checked against its n vertices; none: 0, 1, ..., n - 1.
  Result<std::vector<uint32_t>> readIndices(const tinygltf::Primitive& p, const std::string& what,
                                            size_t n) {
    std::vector<uint32_t> indices;
    if (p.indices >= 0) {
      auto e =
          accessor(p.indices, what + " indices", TINYGLTF_TYPE_SCALAR,
                   {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
      if (!e) return e.error();
      if (e->count > limits_.maxIndices - totalIndices_)
        return fail("{}: {} indices, more than the {} allowed in all", what, e->count,
                    limits_.maxIndices);
      indices.resize(e->count);
      for (size_t i = 0; i < e->count; ++i) {
        const uint8_t* q = e->data + i * e->stride;
        uint32_t v = 0;
        if (e->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
          v = q[0];
        } else if (e->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
          uint16_t s;
          std::memcpy(&s, q, 2);
          v = s;
        } else {
          std::memcpy(&v, q, 4);
        }
        if (v >= n)
          return fail("accessor {} ({} indices): index {} is {}, past the {} vertices", p.indices,
                      what, i, v, n);
        indices[i] = v;
      }
    } else {
      indices.resize(n);
      for (size_t i = 0; i < n; ++i) indices[i] = uint32_t(i);
    }
    return indices;
  }

  Result<void> primitive(const tinygltf::Primitive& p, const std::string& what, Node& parent,
                         int primIndex) {
    bool strip = p.mode == TINYGLTF_MODE_TRIANGLE_STRIP, fan = p.mode == TINYGLTF_MODE_TRIANGLE_FAN;
    if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES && !strip && !fan) {
      out_.warnings.push_back(fmt::format(
          "{}: {}: mode {} (points or lines) skipped; triangles, strips and fans are drawn", name_,
          what, p.mode));
      return {};
    }
    auto attribute = [&](const char* name) {
      auto it = p.attributes.find(name);
      return it == p.attributes.end() ? -2 : it->second;
    };
    int position = attribute("POSITION");
    if (position == -2) return fail("{}: no POSITION attribute", what);
    Mesh mesh;
    auto positions = floats<3>(position, what + " POSITION", {TINYGLTF_COMPONENT_TYPE_FLOAT});
    if (!positions) return positions.error();
    mesh.positions = std::move(*positions);
    size_t n = mesh.positions.size();
    if (int a = attribute("NORMAL"); a != -2) {
      auto normals = floats<3>(a, what + " NORMAL", {TINYGLTF_COMPONENT_TYPE_FLOAT});
      if (!normals) return normals.error();
      mesh.normals = std::move(*normals);
    }
    if (int a = attribute("TEXCOORD_0"); a != -2) {
      auto uvs = floats<2>(a, what + " TEXCOORD_0",
                           {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT});
      if (!uvs) return uvs.error();
      mesh.uvs = std::move(*uvs);  // glTF's v runs down the image, as ours does
    }
    if (int a = attribute("TANGENT"); a != -2) {
      auto tangents = floats<4>(a, what + " TANGENT", {TINYGLTF_COMPONENT_TYPE_FLOAT});
      if (!tangents) return tangents.error();
      mesh.tangents = std::move(*tangents);
    }
    for (auto [size, name] :
         {std::pair{mesh.normals.size(), "NORMAL"}, std::pair{mesh.uvs.size(), "TEXCOORD_0"},
          std::pair{mesh.tangents.size(), "TANGENT"}})
      if (size != 0 && size != n)
        return fail("{}: {} has {} elements, POSITION {}", what, name, size, n);
    totalVertices_ += n;

    auto indices = readIndices(p, what, n);
    if (!indices) return indices.error();
    mesh.indices = strip || fan ? triangleList(*indices, strip) : std::move(*indices);
    if (mesh.indices.size() % 3 != 0)
      return fail("{}: {} indices, not a whole number of triangles", what, mesh.indices.size());
    totalIndices_ += mesh.indices.size();
    if (mesh.indices.empty()) {
      out_.warnings.push_back(fmt::format("{}: {}: no triangles, skipped", name_, what));
      return {};
    }
    if (p.material >= 0 && size_t(p.material) >= m_.materials.size())
      return fail("{}: material {} does not exist (the file has {})", what, p.material,
                  m_.materials.size());

    completeMesh(mesh);
    out_.meshes.push_back(std::move(mesh));
    out_.meshMaterial.push_back(p.material);
    parent.add({.name = fmt::format("{}/{}", parent.name, primIndex),
                .mesh = int(out_.meshes.size()) - 1,
                .material = p.material});
    return {};
  }

  Result<glm::mat4> localTransform(const tinygltf::Node& n, const std::string& where) {
    if (!n.matrix.empty()) {
      if (n.matrix.size() != 16 || !finite(n.matrix))
        return fail("{}: matrix must be 16 finite numbers", where);
      return glm::mat4(glm::make_mat4(n.matrix.data()));  // column-major, as glm
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (!n.translation.empty()) {
      if (n.translation.size() != 3 || !finite(n.translation))
        return fail("{}: translation must be 3 finite numbers", where);
      t = glm::translate(glm::mat4(1.0f), glm::vec3(glm::make_vec3(n.translation.data())));
    }
    if (!n.rotation.empty()) {
      if (n.rotation.size() != 4 || !finite(n.rotation))
        return fail("{}: rotation must be 4 finite numbers (a quaternion)", where);
      glm::quat q(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]),
                  float(n.rotation[2]));
      float len = glm::length(q);
      if (!(len > 1e-6f)) return fail("{}: rotation is a zero quaternion", where);
      r = glm::toMat4(q / len);
    }
    if (!n.scale.empty()) {
      if (n.scale.size() != 3 || !finite(n.scale))
        return fail("{}: scale must be 3 finite numbers", where);
      s = glm::scale(glm::mat4(1.0f), glm::vec3(glm::make_vec3(n.scale.data())));
    }
    return t * r * s;
  }

  Result<Node> node(int index, int depth) {
    if (index < 0 || size_t(index) >= m_.nodes.size())
      return fail("node {} does not exist (the file has {})", index, m_.nodes.size());
    if (state_[size_t(index)] == 1) return fail("node {} is its own ancestor", index);
    if (state_[size_t(index)] == 2) return fail("node {} has two parents", index);
    if (depth > kMaxNodeDepth) return fail("nodes nest deeper than {} levels", kMaxNodeDepth);
    state_[size_t(index)] = 1;
    const tinygltf::Node& n = m_.nodes[size_t(index)];
    std::string where = fmt::format("node {}", index);
    auto local = localTransform(n, where);
    if (!local) return local.error();
    Node out{.name = n.name.empty() ? where : n.name, .local = *local};
    if (n.mesh >= 0) {
      if (size_t(n.mesh) >= m_.meshes.size())
        return fail("{}: mesh {} does not exist (the file has {})", where, n.mesh,
                    m_.meshes.size());
      const tinygltf::Mesh& mesh = m_.meshes[size_t(n.mesh)];
      for (size_t p = 0; p < mesh.primitives.size(); ++p)
        if (auto r = primitive(mesh.primitives[p], fmt::format("mesh {} primitive {}", n.mesh, p),
                               out, int(p));
            !r)
          return r.error();
    }
    for (int child : n.children) {
      auto c = node(child, depth + 1);
      if (!c) return c.error();
      out.add(std::move(*c));
    }
    state_[size_t(index)] = 2;
    return out;
  }

  const tinygltf::Model& m_;
  std::string name_;
  const GltfLimits& limits_;
  GltfModel out_;
  std::vector<int> state_;  // per node: 0 unseen, 1 on the current path, 2 done
  std::set<int> unusable_;  // images warned of: missing or undecodable
  uint64_t totalVertices_ = 0, totalIndices_ = 0;
};

}  // namespace

Result<GltfModel> parseGltf(std::span<const uint8_t> bytes, const std::string& name,
                            const std::string& baseDir, const GltfLimits& limits) {
  std::string warn;
  auto model = readGltfModel(bytes, name, baseDir, limits, warn);
  if (!model) return model.error();
  auto converted = Converter(*model, name, limits).run();
  if (!converted) return converted.error();
  // tinygltf's first warning that is not of a missing image (which the converter named).
  std::istringstream lines(warn);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && !line.starts_with("File not found") &&
        !line.starts_with("Failed to load external")) {
      converted->warnings.push_back(fmt::format("{}: {}", name, printable(line)));
      break;
    }
  return converted;
}

Result<GltfModel> loadGltf(const std::string& path, const GltfLimits& limits) {
  std::error_code ec;
  uint64_t size = fs::file_size(path, ec);
  if (!ec && size > limits.maxFileBytes)
    return makeError("{}: {} bytes, more than the {} allowed", path, size, limits.maxFileBytes);
  auto bytes = readFile(path);
  if (!bytes) return bytes.error();
  std::string dir = fs::path(path).parent_path().string();
  return parseGltf(*bytes, path, dir.empty() ? "." : dir, limits);
}

PhongTerms phongFromMetallicRoughness(glm::vec3 baseColor, float metallic, float roughness,
                                      bool blinnPhong) {
  metallic = std::clamp(metallic, 0.0f, 1.0f);
  float alpha = std::max(roughness * roughness, 1e-3f);  // the usual perceptual mapping
  float blinn = std::clamp(2.0f / (alpha * alpha) - 2.0f, 1.0f, 2048.0f);
  return {.color = baseColor * (1.0f - metallic),
          .specular = glm::mix(glm::vec3(0.04f), baseColor, metallic),
          .shininess = blinnPhong ? blinn : std::max(1.0f, blinn / 4.0f)};
}

}  // namespace shadelab
