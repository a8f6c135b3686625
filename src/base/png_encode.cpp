// PNG encoding: stb_image_write's PNG writer (Debian's header) with zlib doing the deflate.
// zlib at its fastest level: rendered frames are large and written often; size matters less.
// (The web build has no zlib: stb's own deflate writes its PNGs.)
#include <cstdlib>

#ifndef __EMSCRIPTEN__
#include <zlib.h>

namespace {

unsigned char* zlibCompress(unsigned char* data, int length, int* outLength, int /*quality*/) {
  uLongf size = compressBound(uLong(length));
  auto* out = static_cast<unsigned char*>(std::malloc(size));
  if (!out || compress2(out, &size, data, uLong(length), Z_BEST_SPEED) != Z_OK) {
    std::free(out);
    return nullptr;
  }
  *outLength = int(size);
  return out;
}

}  // namespace
#define STBIW_ZLIB_COMPRESS zlibCompress
#endif

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb_image_write.h>
#pragma GCC diagnostic pop

#include "base/image_io.h"

namespace shadelab {

namespace {

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  auto* p = static_cast<uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}

}  // namespace

std::vector<uint8_t> encodePng(const Image8& image) {
  // One filter for every row ("sub") instead of stb trying all five per row: faster, and a
  // little smaller for our renders (docs/architecture.md).
  stbi_write_force_png_filter = 1;
  std::vector<uint8_t> out;
  if (!stbi_write_png_to_func(appendBytes, &out, image.width, image.height, image.channels,
                              image.pixels.data(), image.width * image.channels))
    out.clear();
  return out;
}

}  // namespace shadelab
