// glTF import: our own checks of the container, the JSON's depth and every file's size first;
// tinygltf parses; then every index, accessor and number is checked again as it is used.
#include "import/gltf.h"
#include "import/gltf_container.h"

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

  // emissiveFactor times KHR_materials_emissive_strength, and the emissive texture.
  Result<void> emission(const tinygltf::Material& src, const std::string& where,
                        GltfMaterial& mat) {
    if (src.emissiveFactor.size() != 3 || !finite(src.emissiveFactor))
      return fail("{}: emissiveFactor must be 3 finite numbers", where);
    float strength = 1.0f;
    if (auto it = src.extensions.find("KHR_materials_emissive_strength");
        it != src.extensions.end() && it->second.Has("emissiveStrength")) {
      const tinygltf::Value& s = it->second.Get("emissiveStrength");
      double d = s.IsNumber() ? s.GetNumberAsDouble() : -1.0;
      if (!finiteFloat(d) || d < 0.0)
        return fail(
            "{}: KHR_materials_emissive_strength: emissiveStrength must be a finite "
            "number >= 0",
            where);
      strength = float(d);
    }
    mat.emissive =
        glm::clamp(glm::vec3(glm::make_vec3(src.emissiveFactor.data())), 0.0f, 1.0f) * strength;
    auto image = textureImage(src.emissiveTexture.index, where + " emissiveTexture");
    if (!image) return image.error();
    mat.emissiveImage = *image;
    return {};
  }

  // alphaMode: shadelab does not blend. MASK tests baseColorFactor's alpha against alphaCutoff
  // for the whole material; BLEND is tested at 0.5; texture alpha is not read.
  Result<void> alphaTest(const tinygltf::Material& src, const std::string& where,
                         GltfMaterial& mat) {
    if (src.alphaMode.empty() || src.alphaMode == "OPAQUE") return {};
    if (src.alphaMode != "MASK" && src.alphaMode != "BLEND")
      return fail("{}: alphaMode \"{}\", expected OPAQUE, MASK or BLEND", where,
                  printable(src.alphaMode));
    bool mask = src.alphaMode == "MASK";
    if (!finiteFloat(src.alphaCutoff) || src.alphaCutoff < 0.0)
      return fail("{}: alphaCutoff must be a finite number >= 0", where);
    float cutoff = mask ? float(src.alphaCutoff) : 0.5f;
    mat.cutOut = mat.baseColor.w < cutoff;
    out_.warnings.push_back(fmt::format(
        "{}: {} alphaMode {}: shadelab {}alpha-tests the whole material (alpha {} against {}, "
        "texture alpha not read): {}",
        name_, where, src.alphaMode, mask ? "" : "does not blend; it ", mat.baseColor.w, cutoff,
        mat.cutOut ? "left out" : "drawn opaque"));
    return {};
  }

  // A textureInfo's UV set and KHR_texture_transform.
  Result<UvTransform> uvTransform(const tinygltf::ExtensionMap& extensions, int texCoord,
                                  const std::string& where) {
    UvTransform uv{.set = texCoord};
    glm::vec2 offset(0.0f), scale(1.0f);
    float rotation = 0.0f;
    if (auto it = extensions.find("KHR_texture_transform"); it != extensions.end()) {
      const tinygltf::Value& t = it->second;
      auto pair = [&](const char* key, glm::vec2& out) -> Result<void> {
        if (!t.Has(key)) return {};
        const tinygltf::Value& v = t.Get(key);
        if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber() ||
            !finiteFloat(v.Get(0).GetNumberAsDouble()) ||
            !finiteFloat(v.Get(1).GetNumberAsDouble()))
          return fail("{}: KHR_texture_transform {} must be 2 finite numbers", where, key);
        out = {float(v.Get(0).GetNumberAsDouble()), float(v.Get(1).GetNumberAsDouble())};
        return {};
      };
      if (auto r = pair("offset", offset); !r) return r.error();
      if (auto r = pair("scale", scale); !r) return r.error();
      if (t.Has("rotation")) {
        const tinygltf::Value& r = t.Get("rotation");
        if (!r.IsNumber() || !finiteFloat(r.GetNumberAsDouble()))
          return fail("{}: KHR_texture_transform rotation must be a finite number", where);
        rotation = float(r.GetNumberAsDouble());
      }
      if (t.Has("texCoord")) {
        const tinygltf::Value& c = t.Get("texCoord");
        if (!c.IsInt()) return fail("{}: KHR_texture_transform texCoord must be an integer", where);
        uv.set = c.GetNumberAsInt();
      }
    }
    if (uv.set < 0 || uv.set > kMaxTexCoord)
      return fail("{}: texCoord {}, expected 0 to {}", where, uv.set, kMaxTexCoord);
    uv.matrix = textureTransform(offset, rotation, scale);
    return uv;
  }

  // The UVs the material's meshes get: those of its first texture (base color, normal,
  // emissive); a texture that reads others is drawn with them too, with a warning.
  Result<void> uvChoice(const tinygltf::Material& src, const std::string& where,
                        GltfMaterial& mat) {
    const auto& base = src.pbrMetallicRoughness.baseColorTexture;
    const auto& normal = src.normalTexture;
    const auto& emissive = src.emissiveTexture;
    struct Used {
      const char* what;
      int index;
      const tinygltf::ExtensionMap* extensions;
      int texCoord;
    };
    std::optional<UvTransform> chosen;
    const char* chosenBy = "";
    for (const Used& u :
         {Used{"baseColorTexture", base.index, &base.extensions, base.texCoord},
          Used{"normalTexture", normal.index, &normal.extensions, normal.texCoord},
          Used{"emissiveTexture", emissive.index, &emissive.extensions, emissive.texCoord}}) {
      if (u.index < 0) continue;
      auto uv = uvTransform(*u.extensions, u.texCoord, fmt::format("{} {}", where, u.what));
      if (!uv) return uv.error();
      if (!chosen) {
        chosen = *uv;
        chosenBy = u.what;
      } else if (*uv != *chosen) {
        out_.warnings.push_back(fmt::format(
            "{}: {} {} reads other UVs (set or KHR_texture_transform) than its {}; drawn "
            "with the {}'s",
            name_, where, u.what, chosenBy, chosenBy));
      }
    }
    mat.uv = chosen.value_or(UvTransform{});
    return {};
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
    if (auto r = emission(src, where, mat); !r) return r.error();
    if (auto r = uvChoice(src, where, mat); !r) return r.error();
    if (auto r = alphaTest(src, where, mat); !r) return r.error();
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
                            const std::vector<int>& componentTypes) {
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

  // `rawIntegers`: integer components may be unnormalized (KHR_mesh_quantization's positions and
  // UVs), read as the numbers they are.
  template <int N>
  Result<std::vector<glm::vec<N, float>>> floats(int index, const std::string& what,
                                                 const std::vector<int>& componentTypes,
                                                 bool rawIntegers = false) {
    static constexpr int kTypes[] = {0, TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2,
                                     TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4};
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

  // The component types an attribute may have: the core's (glTF 3.7.2.1), and with
  // KHR_mesh_quantization the integer forms it adds.
  std::vector<int> componentTypes(std::string_view attribute) const {
    using V = std::vector<int>;
    const int f = TINYGLTF_COMPONENT_TYPE_FLOAT, b = TINYGLTF_COMPONENT_TYPE_BYTE,
              ub = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, s = TINYGLTF_COMPONENT_TYPE_SHORT,
              us = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    if (attribute == "COLOR_0") return V{f, ub, us};
    if (!quantized_) return attribute.starts_with("TEXCOORD") ? V{f, ub, us} : V{f};
    if (attribute == "NORMAL" || attribute == "TANGENT") return V{f, b, s};
    return V{f, b, ub, s, us};  // POSITION, TEXCOORD_n
  }

  template <int N>
  Result<std::vector<glm::vec<N, float>>> attribute(int index, const std::string& what,
                                                    std::string_view name) {
    return floats<N>(index, fmt::format("{} {}", what, name), componentTypes(name),
                     quantized_ && (name == "POSITION" || name.starts_with("TEXCOORD")));
  }

  // POSITION, NORMAL, the material's UV set through its transform, TANGENT and COLOR_0.
  Result<void> attributes(const tinygltf::Primitive& p, const std::string& what, Mesh& mesh) {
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

  Result<void> primitive(const tinygltf::Primitive& p, const std::string& what, Node& parent,
                         int primIndex) {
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
  bool quantized_ = false;  // the file uses KHR_mesh_quantization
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
