// libFuzzer: glTF import. The input is a .gltf (JSON) or a .glb; external files point nowhere.
#include <cstddef>
#include <cstdint>
#include <span>

#include "scene/gltf.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto model =
      shadelab::parseGltf(std::span(data, size), "fuzz.gltf", "/nonexistent-shadelab-fuzz");
  if (model)
    for (const shadelab::Mesh& mesh : model->meshes)
      for (uint32_t i : mesh.indices)
        if (i >= mesh.positions.size()) __builtin_trap();  // an index we let through
  return 0;
}
