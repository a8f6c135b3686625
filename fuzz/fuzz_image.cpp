// libFuzzer: image decoding (PNG, JPG, BMP, TGA, HDR...) as 8-bit and as float, with limits
// small enough that a lying header cannot make the fuzzer run out of memory.
#include <cstddef>
#include <cstdint>
#include <span>

#include "base/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  shadelab::ImageLimits limits{.maxSide = 4096, .maxDecodedBytes = uint64_t(64) << 20};
  auto bytes = std::span(data, size);
  auto image = shadelab::decodeImage8(bytes, "fuzz", 0, limits);
  if (image && image->pixels.size() !=
                   size_t(image->width) * size_t(image->height) * size_t(image->channels))
    __builtin_trap();
  (void)shadelab::decodeImageF(bytes, "fuzz", 3, limits);
  return 0;
}
