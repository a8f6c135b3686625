// libFuzzer entry for fuzz/inputs.h's sceneInput (scripts/fuzz scene SECONDS).
#include "inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!shadelab::fuzz::sceneInput(std::span(data, size))) __builtin_trap();
  return 0;
}
