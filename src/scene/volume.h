// 3D textures for screen passes: Shadertoy's volume inputs (its Grey and RGBA Noise3D), read
// from its .bin files, or a neutral grey where the file is not there.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "base/error.h"

namespace shadelab {

struct Volume {
  std::string name;  // the file read, or "grey"
  int width = 1, height = 1, depth = 1;
  int channels = 1;             // 1 to 4
  bool isFloat = false;         // 32-bit floats, else bytes
  std::vector<uint8_t> texels;  // x fastest, then y, then z; a float as its 4 bytes
  float grey = 0.5f;            // a grey volume's value
  bool operator==(const Volume&) const = default;
};

// Largest side and texel count a volume file may have.
inline constexpr int kMaxVolumeSide = 1024;
inline constexpr uint64_t kMaxVolumeTexels = uint64_t(1) << 26;

// Shadertoy's .bin volume, as its effect.js reads one: a 20-byte header — a signature, then the
// x, y and z sizes (each a little-endian uint32), the channels (uint8, 1 to 4), a layout
// (uint8), a format (uint16: 0 bytes, 10 32-bit floats) — then the texels. Anything else is one
// line naming the file and what was expected.
Result<Volume> loadShadertoyVolume(const std::string& path);
// `value` in one channel, 32 a side as Shadertoy's noise volumes (so that a texelFetch within
// theirs is within it).
inline constexpr int kGreyVolumeSide = 32;
Volume greyVolume(float value);

}  // namespace shadelab
