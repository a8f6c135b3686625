// libFuzzer entry for fuzz/inputs.h's shaderInput (scripts/fuzz shader SECONDS).
#include "inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!shadelab::fuzz::shaderInput(std::span(data, size))) __builtin_trap();
  return 0;
}
