// glTF import: accessors read and checked (type, component type, inside their views and
// buffers), and a primitive's indices (the converter's half that reads raw data; gltf_converter.h).
#include <cstring>

#include <fmt/format.h>

#include "import/gltf_converter.h"

namespace shadelab::gltf_detail {

// An accessor's elements, checked: type, component type, inside its view and its buffer.
Result<Elements> Converter::accessor(int index, const std::string& what, int type,
                                     const std::vector<int>& componentTypes) {
  if (index < 0 || size_t(index) >= m_.accessors.size())
    return fail("{}: accessor {} does not exist (the file has {})", what, index,
                m_.accessors.size());
  const tinygltf::Accessor& a = m_.accessors[size_t(index)];
  std::string where = fmt::format("accessor {} ({})", index, what);
  if (a.sparse.isSparse) return fail("{}: sparse accessors are not supported", where);
  if (a.type != type)
    return fail("{}: type {}, expected {}", where, typeComponents(a.type) ? a.type : -1,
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
      return fail("{}: {} elements at byte {} need {} bytes; buffer view {} has {}", where, a.count,
                  a.byteOffset, end, a.bufferView, v.byteLength);
  }
  e.data = buffer.data() + v.byteOffset + a.byteOffset;
  return e;
}

// The primitive's indices, each checked against its n vertices; none: 0, 1, ..., n - 1.
Result<std::vector<uint32_t>> Converter::readIndices(const tinygltf::Primitive& p,
                                                     const std::string& what, size_t n) {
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
std::vector<int> Converter::componentTypes(std::string_view attribute) const {
  using V = std::vector<int>;
  const int f = TINYGLTF_COMPONENT_TYPE_FLOAT, b = TINYGLTF_COMPONENT_TYPE_BYTE,
            ub = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, s = TINYGLTF_COMPONENT_TYPE_SHORT,
            us = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  if (attribute == "COLOR_0") return V{f, ub, us};
  if (!quantized_) return attribute.starts_with("TEXCOORD") ? V{f, ub, us} : V{f};
  if (attribute == "NORMAL" || attribute == "TANGENT") return V{f, b, s};
  return V{f, b, ub, s, us};  // POSITION, TEXCOORD_n
}

}  // namespace shadelab::gltf_detail
