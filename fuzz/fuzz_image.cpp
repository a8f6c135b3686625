// libFuzzer entry for fuzz/inputs.h's imageInput (scripts/fuzz image SECONDS).
#include "inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!shadelab::fuzz::imageInput(std::span(data, size))) __builtin_trap();
  return 0;
}
