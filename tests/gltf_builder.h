// Writes small glTF files for the tests: a mesh's buffers and accessors, with the JSON's other
// parts (materials, nodes, scenes...) given as text so a test can break any of them.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "scene/mesh.h"

namespace shadelab::test {

struct GltfParts {
  Mesh mesh;  // positions required; normals, uvs and indices written when present
  bool tangents = false;
  std::string bufferUri = "model.bin";  // "" for a GLB's BIN chunk
  std::string materials = R"([{"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1]}}])";
  std::string textures = "[]", images = "[]";
  std::string nodes = R"([{"mesh": 0}])";
  std::string scenes = R"([{"nodes": [0]}])";
  int material = 0;               // the primitive's; -1 for none
  std::vector<glm::vec4> colors;  // COLOR_0 (VEC4 float) when present
  std::vector<glm::vec2> uvs1;    // TEXCOORD_1 when present
  // KHR_mesh_quantization: positions as SHORT integers (the mesh's must be whole numbers),
  // normals as normalized BYTE (padded to 4 bytes), UVs as normalized UNSIGNED_SHORT.
  bool quantized = false;
  std::string extensionsUsed = "[]", extensionsRequired = "[]";
};

struct GltfFile {
  std::string json;
  std::vector<uint8_t> bin;
};

// The buffer being written: each add() appends its data as a buffer view and an accessor.
struct GltfBuffer {
  std::vector<uint8_t> bin;
  std::string views, accessors;
  int index = 0;
  int add(const void* data, size_t bytes, size_t count, const char* type, int component,
          const std::string& extra, int target, size_t stride = 0) {
    size_t offset = bin.size();
    const auto* b = static_cast<const uint8_t*>(data);
    bin.insert(bin.end(), b, b + bytes);
    while (bin.size() % 4) bin.push_back(0);
    std::string byteStride = stride ? fmt::format(", \"byteStride\": {}", stride) : "";
    views +=
        fmt::format("{}{{\"buffer\": 0, \"byteOffset\": {}, \"byteLength\": {}, \"target\": {}{}}}",
                    index ? ", " : "", offset, bytes, target, byteStride);
    accessors += fmt::format(
        "{}{{\"bufferView\": {}, \"componentType\": {}, \"count\": {}, \"type\": \"{}\"{}}}",
        index ? ", " : "", index, component, count, type, extra);
    return index++;
  }
};

// POSITION, NORMAL and TEXCOORD_0 as shorts, bytes and normalized shorts (KHR_mesh_quantization).
inline std::string quantizedAttributes(GltfBuffer& buffer, const Mesh& m,
                                       const std::string& bounds) {
  std::vector<int16_t> q;  // 4 shorts a vertex: 8-byte aligned elements
  for (const glm::vec3& v : m.positions)
    q.insert(q.end(), {int16_t(v.x), int16_t(v.y), int16_t(v.z), 0});
  std::string attributes = fmt::format(
      "\"POSITION\": {}",
      buffer.add(q.data(), q.size() * 2, m.positions.size(), "VEC3", 5122, bounds, 34962, 8));
  if (!m.normals.empty()) {
    std::vector<int8_t> n;
    for (const glm::vec3& v : m.normals)
      n.insert(n.end(), {int8_t(std::lround(v.x * 127)), int8_t(std::lround(v.y * 127)),
                         int8_t(std::lround(v.z * 127)), 0});
    attributes +=
        fmt::format(", \"NORMAL\": {}", buffer.add(n.data(), n.size(), m.normals.size(), "VEC3",
                                                   5120, ", \"normalized\": true", 34962, 4));
  }
  if (!m.uvs.empty()) {
    std::vector<uint16_t> t;
    for (const glm::vec2& v : m.uvs)
      t.insert(t.end(), {uint16_t(std::lround(v.x * 65535)), uint16_t(std::lround(v.y * 65535))});
    attributes +=
        fmt::format(", \"TEXCOORD_0\": {}", buffer.add(t.data(), t.size() * 2, m.uvs.size(), "VEC2",
                                                       5123, ", \"normalized\": true", 34962));
  }
  return attributes;
}

inline GltfFile buildGltf(const GltfParts& p) {
  GltfBuffer buffer;
  auto add = [&](const void* data, size_t bytes, size_t count, const char* type, int component,
                 const std::string& extra, int target) {
    return buffer.add(data, bytes, count, type, component, extra, target);
  };
  std::string attributes;
  const Mesh& m = p.mesh;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& v : m.positions) lo = glm::min(lo, v), hi = glm::max(hi, v);
  std::string bounds = fmt::format(", \"min\": [{}, {}, {}], \"max\": [{}, {}, {}]", lo.x, lo.y,
                                   lo.z, hi.x, hi.y, hi.z);
  if (p.quantized) {
    attributes = quantizedAttributes(buffer, m, bounds);
  } else {
    int pos = add(m.positions.data(), m.positions.size() * 12, m.positions.size(), "VEC3", 5126,
                  bounds, 34962);
    attributes = fmt::format("\"POSITION\": {}", pos);
    if (!m.normals.empty())
      attributes += fmt::format(", \"NORMAL\": {}", add(m.normals.data(), m.normals.size() * 12,
                                                        m.normals.size(), "VEC3", 5126, "", 34962));
    if (!m.uvs.empty())
      attributes += fmt::format(", \"TEXCOORD_0\": {}", add(m.uvs.data(), m.uvs.size() * 8,
                                                            m.uvs.size(), "VEC2", 5126, "", 34962));
  }
  if (!p.uvs1.empty())
    attributes += fmt::format(", \"TEXCOORD_1\": {}", add(p.uvs1.data(), p.uvs1.size() * 8,
                                                          p.uvs1.size(), "VEC2", 5126, "", 34962));
  if (!p.colors.empty())
    attributes += fmt::format(", \"COLOR_0\": {}", add(p.colors.data(), p.colors.size() * 16,
                                                       p.colors.size(), "VEC4", 5126, "", 34962));
  if (p.tangents && !m.tangents.empty())
    attributes += fmt::format(", \"TANGENT\": {}", add(m.tangents.data(), m.tangents.size() * 16,
                                                       m.tangents.size(), "VEC4", 5126, "", 34962));
  std::string indices;
  if (!m.indices.empty()) {
    std::vector<uint16_t> shorts(m.indices.begin(), m.indices.end());
    indices = fmt::format(", \"indices\": {}", add(shorts.data(), shorts.size() * 2, shorts.size(),
                                                   "SCALAR", 5123, "", 34963));
  }
  GltfFile f{.json = {}, .bin = buffer.bin};
  std::string uri = p.bufferUri.empty() ? "" : fmt::format(", \"uri\": \"{}\"", p.bufferUri);
  std::string material = p.material >= 0 ? fmt::format(", \"material\": {}", p.material) : "";
  f.json = fmt::format(
      R"({{"asset": {{"version": "2.0"}}, "extensionsUsed": {}, "extensionsRequired": {},
"scene": 0, "scenes": {}, "nodes": {},
"meshes": [{{"primitives": [{{"attributes": {{{}}}{}{}}}]}}],
"materials": {}, "textures": {}, "images": {},
"buffers": [{{"byteLength": {}{}}}],
"bufferViews": [{}],
"accessors": [{}]}})",
      p.extensionsUsed, p.extensionsRequired, p.scenes, p.nodes, attributes, indices, material,
      p.materials, p.textures, p.images, buffer.bin.size(), uri, buffer.views, buffer.accessors);
  return f;
}

// The GLB container: header, JSON chunk (space-padded), BIN chunk (zero-padded).
inline std::vector<uint8_t> glbBytes(const std::string& json, const std::vector<uint8_t>& bin) {
  std::string j = json;
  while (j.size() % 4) j += ' ';
  std::vector<uint8_t> b = bin;
  while (b.size() % 4) b.push_back(0);
  std::vector<uint8_t> out;
  auto u32 = [&](uint32_t v) {
    uint8_t bytes[4];
    std::memcpy(bytes, &v, 4);
    out.insert(out.end(), bytes, bytes + 4);
  };
  uint32_t total = 12 + 8 + uint32_t(j.size()) + (b.empty() ? 0 : 8 + uint32_t(b.size()));
  u32(0x46546C67), u32(2), u32(total);
  u32(uint32_t(j.size())), u32(0x4E4F534A);
  out.insert(out.end(), j.begin(), j.end());
  if (!b.empty()) {
    u32(uint32_t(b.size())), u32(0x004E4942);
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

inline void writeBytes(const std::string& path, const void* data, size_t size) {
  std::ofstream out(path, std::ios::binary);
  out.write(static_cast<const char*>(data), std::streamsize(size));
}

// `dir/name.gltf` and its `model.bin` (or whatever bufferUri says).
inline std::string writeGltf(const std::string& dir, const std::string& name, const GltfFile& f,
                             const std::string& binName = "model.bin") {
  std::string path = dir + "/" + name + ".gltf";
  writeBytes(path, f.json.data(), f.json.size());
  writeBytes(dir + "/" + binName, f.bin.data(), f.bin.size());
  return path;
}

}  // namespace shadelab::test
