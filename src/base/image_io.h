// Image files: PNG/JPG/HDR in through stb_image (size checked before decoding), PNG/PGM/PPM out.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "base/error.h"
#include "base/image.h"

namespace shadelab {

// Refuse images larger than this before decoding a single pixel.
struct ImageLimits {
  int maxSide = 16384;
  uint64_t maxDecodedBytes = uint64_t(1) << 30;
};

// PNG, JPG, BMP, TGA... as 8-bit. `channels` 0 keeps the file's own count.
Result<Image8> loadImage8(const std::string& path, int channels = 0, ImageLimits limits = {});
Result<Image8> decodeImage8(std::span<const uint8_t> bytes, const std::string& name,
                            int channels = 0, ImageLimits limits = {});
// Radiance HDR as linear float (8-bit files are decoded and converted from sRGB).
Result<ImageF> loadImageF(const std::string& path, int channels = 0, ImageLimits limits = {});
Result<ImageF> decodeImageF(std::span<const uint8_t> bytes, const std::string& name,
                            int channels = 0, ImageLimits limits = {});

// Encodes by the extension: .png, .ppm (3 channels), .pgm (1 channel; others are converted).
Result<void> saveImage(const Image8& image, const std::string& path);
Result<void> savePng(const Image8& image, const std::string& path);
Result<void> savePnm(const Image8& image, const std::string& path);

std::vector<uint8_t> encodePng(const Image8& image);
std::vector<uint8_t> encodePnm(const Image8& image);

}  // namespace shadelab
