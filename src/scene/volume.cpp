// Shadertoy's volume files (scene/volume.h).
#include "scene/volume.h"

#include <algorithm>
#include <cmath>

#include "base/file.h"

namespace shadelab {

namespace {

constexpr size_t kHeaderBytes = 20;

uint32_t le32(const std::vector<uint8_t>& b, size_t at) {
  return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 |
         uint32_t(b[at + 3]) << 24;
}

}  // namespace

Result<Volume> loadShadertoyVolume(const std::string& path) {
  auto bytes = readFile(path, kHeaderBytes + kMaxVolumeTexels * 16);
  if (!bytes) return bytes.error();
  const std::vector<uint8_t>& b = *bytes;
  if (b.size() < kHeaderBytes)
    return makeError("{}: {} bytes: expected Shadertoy's volume, a 20-byte header and its texels",
                     path, b.size());
  uint32_t x = le32(b, 4), y = le32(b, 8), z = le32(b, 12);
  int channels = b[16], format = int(b[18]) | int(b[19]) << 8;
  auto side = [](uint32_t s) { return s >= 1 && s <= uint32_t(kMaxVolumeSide); };
  if (!side(x) || !side(y) || !side(z) || uint64_t(x) * y * z > kMaxVolumeTexels)
    return makeError("{}: a volume of {}x{}x{}: expected sides of 1 to {} ({} texels at most)",
                     path, x, y, z, kMaxVolumeSide, kMaxVolumeTexels);
  if (channels < 1 || channels > 4 || (format != 0 && format != 10))
    return makeError(
        "{}: {} channels in format {}: expected 1 to 4 channels, format 0 (bytes) or "
        "10 (32-bit floats)",
        path, channels, format);
  size_t size = size_t(x) * y * z * size_t(channels) * (format == 10 ? 4 : 1);
  if (b.size() - kHeaderBytes < size)
    return makeError("{}: {} bytes of texels where a {}x{}x{} volume of {} channels has {}", path,
                     b.size() - kHeaderBytes, x, y, z, channels, size);
  Volume v{.name = path,
           .width = int(x),
           .height = int(y),
           .depth = int(z),
           .channels = channels,
           .isFloat = format == 10};
  v.texels.assign(b.begin() + kHeaderBytes, b.begin() + std::ptrdiff_t(kHeaderBytes + size));
  return v;
}

Volume greyVolume(float value) {
  uint8_t byte = uint8_t(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
  int side = kGreyVolumeSide;
  return {.name = "grey",
          .width = side,
          .height = side,
          .depth = side,
          .texels = std::vector<uint8_t>(size_t(side * side * side), byte),
          .grey = value};
}

}  // namespace shadelab
