// libFuzzer entry for fuzz/inputs.h's brdfInput (scripts/fuzz brdf SECONDS).
#include "inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!shadelab::fuzz::brdfInput(std::span(data, size))) __builtin_trap();
  return 0;
}
