// glTF import's first half: our checks of the container (GLB chunks, JSON depth, file sizes,
// image views) around tinygltf's parse, and the accessor layout helpers the conversion uses.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <span>
#include <string>

#include "base/error.h"
#include "import/gltf.h"

namespace shadelab::gltf_detail {

inline constexpr int kMaxNodeDepth = 256;  // our scene graph is walked recursively
inline constexpr int kMaxTexCoord = 7;     // TEXCOORD_0 to TEXCOORD_7
// The extensions whose data this importer decodes: a file may require them.
inline constexpr const char* kDecodedExtensions[] = {
    "KHR_mesh_quantization", "KHR_texture_transform", "KHR_materials_emissive_strength"};

// tinygltf's model of the file, after our container and size checks; `warn`: its warnings.
Result<tinygltf::Model> readGltfModel(std::span<const uint8_t> bytes, const std::string& name,
                                      const std::string& baseDir, const GltfLimits& limits,
                                      std::string& warn);

std::string firstLine(const std::string& text);
// Finite as the floats we keep: 1e300 is a finite double but an infinite float.
bool finiteFloat(double x);
bool finite(std::span<const double> v);
int componentBytes(int type);
const char* componentName(int type);
int typeComponents(int type);

// An accessor's elements as checked: where they start, how many, how far apart.
struct Elements {
  const uint8_t* data = nullptr;
  size_t count = 0, stride = 0;
  int components = 0, componentType = 0;
  bool normalized = false;
};
// Element i's component c as a float: normalized integers mapped to 0..1 or -1..1 (glTF 3.11),
// others as they are.
float component(const Elements& e, size_t i, int c);

}  // namespace shadelab::gltf_detail
