// libFuzzer: OBJ import. The input is an .obj's text; its mtllib points nowhere.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/obj.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  auto model = shadelab::parseObj(text, "fuzz.obj", "/nonexistent-shadelab-fuzz");
  if (model)
    for (const shadelab::ObjPart& part : model->parts)
      for (uint32_t i : part.mesh.indices)
        if (i >= part.mesh.positions.size()) __builtin_trap();  // an index we let through
  return 0;
}
