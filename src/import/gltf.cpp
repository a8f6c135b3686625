// glTF import: our own checks of the container, the JSON's depth and every file's size first;
// tinygltf parses; then every index, accessor and number is checked again as it is used.
#include "import/gltf.h"
#include "import/gltf_container.h"
#include "import/gltf_converter.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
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

}  // namespace

namespace gltf_detail {

Result<GltfModel> Converter::run() {
  if (m_.scenes.empty()) return fail("the file has no scene, expected at least one");
  int sceneIndex = m_.defaultScene < 0 ? 0 : m_.defaultScene;
  if (size_t(sceneIndex) >= m_.scenes.size())
    return fail("scene {} is the default, but there are {} scenes", sceneIndex, m_.scenes.size());
  if (m_.nodes.size() > size_t(limits_.maxNodes))
    return fail("{} nodes, more than the {} allowed", m_.nodes.size(), limits_.maxNodes);
  quantized_ = std::find(m_.extensionsUsed.begin(), m_.extensionsUsed.end(),
                         "KHR_mesh_quantization") != m_.extensionsUsed.end();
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

// `rawIntegers`: integer components may be unnormalized (KHR_mesh_quantization's positions and
// UVs), read as the numbers they are.
template <int N>
Result<std::vector<glm::vec<N, float>>> Converter::floats(int index, const std::string& what,
                                                          const std::vector<int>& componentTypes,
                                                          bool rawIntegers) {
  static constexpr int kTypes[] = {0, TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_VEC3,
                                   TINYGLTF_TYPE_VEC4};
  auto e = accessor(index, what, kTypes[N], componentTypes);
  if (!e) return e.error();
  if (e->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !e->normalized && !rawIntegers)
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

template <int N>
Result<std::vector<glm::vec<N, float>>> Converter::attribute(int index, const std::string& what,
                                                             std::string_view name) {
  return floats<N>(index, fmt::format("{} {}", what, name), componentTypes(name),
                   quantized_ && (name == "POSITION" || name.starts_with("TEXCOORD")));
}

// POSITION, NORMAL, the material's UV set through its transform, TANGENT and COLOR_0.
Result<void> Converter::attributes(const tinygltf::Primitive& p, const std::string& what,
                                   Mesh& mesh) {
  auto find = [&](const std::string& name) {
    auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -2 : it->second;
  };
  auto positions = attribute<3>(find("POSITION"), what, "POSITION");
  if (!positions) return positions.error();
  mesh.positions = std::move(*positions);
  size_t n = mesh.positions.size();
  if (int a = find("NORMAL"); a != -2) {
    auto normals = attribute<3>(a, what, "NORMAL");
    if (!normals) return normals.error();
    mesh.normals = std::move(*normals);
  }
  UvTransform uv = p.material >= 0 ? out_.materials[size_t(p.material)].uv : UvTransform{};
  std::string uvName = fmt::format("TEXCOORD_{}", uv.set);
  if (int a = find(uvName); a != -2) {
    auto uvs = attribute<2>(a, what, uvName);
    if (!uvs) return uvs.error();
    mesh.uvs = std::move(*uvs);  // glTF's v runs down the image, as ours does
    if (uv.matrix != glm::mat3(1.0f))
      for (glm::vec2& t : mesh.uvs) t = glm::vec2(uv.matrix * glm::vec3(t, 1.0f));
  } else if (uv.set != 0) {
    return fail("{}: material {}'s textures read {}, which the primitive does not have", what,
                p.material, uvName);
  }
  // The file's tangents follow TEXCOORD_0 as it is; other UVs get their own (completeMesh).
  bool ownTangents = uv.set == 0 && uv.matrix == glm::mat3(1.0f);
  if (int a = find("TANGENT"); a != -2 && ownTangents) {
    auto tangents = attribute<4>(a, what, "TANGENT");
    if (!tangents) return tangents.error();
    mesh.tangents = std::move(*tangents);
  }
  if (int a = find("COLOR_0"); a != -2) {
    bool rgba =
        size_t(a) < m_.accessors.size() && m_.accessors[size_t(a)].type == TINYGLTF_TYPE_VEC4;
    if (rgba) {
      auto colors = attribute<4>(a, what, "COLOR_0");
      if (!colors) return colors.error();
      mesh.colors = std::move(*colors);
    } else {
      auto colors = attribute<3>(a, what, "COLOR_0");
      if (!colors) return colors.error();
      for (glm::vec3 c : *colors) mesh.colors.emplace_back(c, 1.0f);
    }
    for (glm::vec4& c : mesh.colors) c = glm::clamp(c, 0.0f, 1.0f);  // linear, 0..1
  }
  for (auto [size, name] :
       {std::pair{mesh.normals.size(), "NORMAL"}, std::pair{mesh.uvs.size(), uvName.c_str()},
        std::pair{mesh.tangents.size(), "TANGENT"}, std::pair{mesh.colors.size(), "COLOR_0"}})
    if (size != 0 && size != n)
      return fail("{}: {} has {} elements, POSITION {}", what, name, size, n);
  return {};
}

Result<void> Converter::primitive(const tinygltf::Primitive& p, const std::string& what,
                                  Node& parent, int primIndex) {
  bool strip = p.mode == TINYGLTF_MODE_TRIANGLE_STRIP, fan = p.mode == TINYGLTF_MODE_TRIANGLE_FAN;
  if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES && !strip && !fan) {
    out_.warnings.push_back(fmt::format(
        "{}: {}: mode {} (points or lines) skipped; triangles, strips and fans are drawn", name_,
        what, p.mode));
    return {};
  }
  if (!p.attributes.count("POSITION")) return fail("{}: no POSITION attribute", what);
  if (p.material >= 0 && size_t(p.material) >= m_.materials.size())
    return fail("{}: material {} does not exist (the file has {})", what, p.material,
                m_.materials.size());
  if (p.material >= 0 && out_.materials[size_t(p.material)].cutOut) return {};
  Mesh mesh;
  if (auto r = attributes(p, what, mesh); !r) return r.error();
  size_t n = mesh.positions.size();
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

  completeMesh(mesh);
  out_.meshes.push_back(std::move(mesh));
  out_.meshMaterial.push_back(p.material);
  parent.add({.name = fmt::format("{}/{}", parent.name, primIndex),
              .mesh = int(out_.meshes.size()) - 1,
              .material = p.material});
  return {};
}

Result<glm::mat4> Converter::localTransform(const tinygltf::Node& n, const std::string& where) {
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

Result<Node> Converter::node(int index, int depth) {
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
      return fail("{}: mesh {} does not exist (the file has {})", where, n.mesh, m_.meshes.size());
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

}  // namespace gltf_detail

Result<GltfModel> parseGltf(std::span<const uint8_t> bytes, const std::string& name,
                            const std::string& baseDir, const GltfLimits& limits) {
  std::string warn;
  auto model = readGltfModel(bytes, name, baseDir, limits, warn);
  if (!model) return model.error();
  auto converted = gltf_detail::Converter(*model, name, limits).run();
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

glm::mat3 textureTransform(glm::vec2 offset, float rotation, glm::vec2 scale) {
  float c = std::cos(rotation), s = std::sin(rotation);
  // Columns: u' = c sx u + s sy v + ox, v' = -s sx u + c sy v + oy.
  return glm::mat3(glm::vec3(c * scale.x, -s * scale.x, 0.0f),
                   glm::vec3(s * scale.y, c * scale.y, 0.0f), glm::vec3(offset, 1.0f));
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
