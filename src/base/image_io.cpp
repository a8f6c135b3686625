// Image decode/encode on top of stb_image / stb_image_write (Debian's libstb).
#include "base/image_io.h"

#include <stb_image.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <memory>

#include "base/color.h"
#include "base/file.h"

namespace shadelab {

namespace {

struct StbFree {
  void operator()(void* p) const { stbi_image_free(p); }
};

// A PNG's size from its IHDR chunk. stb_image refuses very large PNGs in stbi_info with a
// generic message, so PNG sizes are read here to say what is wrong.
bool peekPngSize(std::span<const uint8_t> b, uint32_t& w, uint32_t& h) {
  static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 24 || std::memcmp(b.data(), kSignature, 8) != 0 ||
      std::memcmp(&b[12], "IHDR", 4) != 0)
    return false;
  auto be32 = [&](size_t i) {
    return uint32_t(b[i]) << 24 | uint32_t(b[i + 1]) << 16 | uint32_t(b[i + 2]) << 8 | b[i + 3];
  };
  w = be32(16);
  h = be32(20);
  return true;
}

// Every PNG chunk must lie inside the file: stb_image grows its buffer to what an IDAT chunk
// claims before reading it (a 100-byte file asked for 2 GiB; found by scripts/fuzz image).
Result<void> checkPngChunks(std::span<const uint8_t> b, const std::string& name) {
  auto be32 = [&](size_t i) {
    return uint32_t(b[i]) << 24 | uint32_t(b[i + 1]) << 16 | uint32_t(b[i + 2]) << 8 | b[i + 3];
  };
  size_t at = 8;
  while (at + 8 <= b.size()) {
    uint64_t length = be32(at);
    std::string type = printable(std::string_view(reinterpret_cast<const char*>(&b[at + 4]), 4));
    if (at + 12 + length > b.size())
      return makeError("{}: PNG chunk '{}' at byte {} claims {} bytes, past the end of the file",
                       name, type, at, length);
    if (type == "IEND") break;
    at += 12 + length;
  }
  return {};
}

Result<void> checkSize(uint64_t w, uint64_t h, const std::string& name, const ImageLimits& limits) {
  if (w == 0 || h == 0) return makeError("{}: image has zero size ({}x{})", name, w, h);
  if (w > uint64_t(limits.maxSide) || h > uint64_t(limits.maxSide))
    return makeError("{}: image is {}x{}, larger than the {} px per side this tool accepts", name,
                     w, h, limits.maxSide);
  return {};
}

// Reads the header only and rejects sizes we will not decode.
Result<int> checkHeader(std::span<const uint8_t> bytes, const std::string& name, int channels,
                        int bytesPerChannel, const ImageLimits& limits) {
  if (bytes.empty()) return makeError("{}: file is empty, expected an image", name);
  if (bytes.size() > size_t(INT_MAX)) return makeError("{}: file is too large", name);
  uint32_t pw = 0, ph = 0;
  if (peekPngSize(bytes, pw, ph)) {
    if (auto r = checkSize(pw, ph, name, limits); !r) return r.error();
    if (auto r = checkPngChunks(bytes, name); !r) return r.error();
  }
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n))
    return makeError("{}: not a readable image ({}); expected PNG, JPG, BMP, TGA or HDR", name,
                     printable(stbi_failure_reason()));
  if (auto r = checkSize(uint64_t(std::max(w, 0)), uint64_t(std::max(h, 0)), name, limits); !r)
    return r.error();
  int c = channels ? channels : n;
  // stb decodes 16-bit files at 16 bits first, in the file's channel count.
  int wide = stbi_is_16_bit_from_memory(bytes.data(), int(bytes.size())) ? 2 : 1;
  uint64_t decoded = uint64_t(w) * uint64_t(h) * uint64_t(std::max({c, n, 1})) *
                     uint64_t(std::max(bytesPerChannel, wide));
  if (decoded > limits.maxDecodedBytes)
    return makeError("{}: image would decode to {} MiB, more than the {} MiB limit", name,
                     decoded >> 20, limits.maxDecodedBytes >> 20);
  return c;
}

}  // namespace

Result<Image8> decodeImage8(std::span<const uint8_t> bytes, const std::string& name, int channels,
                            ImageLimits limits) {
  auto c = checkHeader(bytes, name, channels, 1, limits);
  if (!c) return c.error();
  // stb decodes in the file's own channel count (0) and we convert: stb's own conversion inside
  // its loaders overflowed the heap on a 16-bit PNM (found by scripts/fuzz image).
  int w = 0, h = 0, n = 0;
  std::unique_ptr<uint8_t, StbFree> data(
      stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n, 0));
  if (!data)
    return makeError("{}: cannot decode image: {}", name, printable(stbi_failure_reason()));
  if (n < 1 || n > 4) return makeError("{}: {} channels, expected 1 to 4", name, n);
  Image8 image = Image8::create(w, h, n);
  std::memcpy(image.pixels.data(), data.get(), image.pixels.size());
  return channels ? convertChannels(image, channels) : image;
}

Result<Image8> loadImage8(const std::string& path, int channels, ImageLimits limits) {
  auto bytes = readFile(path);
  if (!bytes) return bytes.error();
  return decodeImage8(*bytes, path, channels, limits);
}

Result<ImageF> decodeImageF(std::span<const uint8_t> bytes, const std::string& path, int channels,
                            ImageLimits limits) {
  auto c = checkHeader(bytes, path, channels, 4, limits);
  if (!c) return c.error();
  if (!stbi_is_hdr_from_memory(bytes.data(), int(bytes.size()))) {
    auto image8 = decodeImage8(bytes, path, channels, limits);
    if (!image8) return image8.error();
    ImageF image = ImageF::create(image8->width, image8->height, image8->channels);
    for (size_t i = 0; i < image.pixels.size(); ++i) {
      bool alpha = image.channels == 4 && i % 4 == 3;
      uint8_t v = image8->pixels[i];
      image.pixels[i] = alpha ? float(v) / 255.0f : srgb8ToLinear(v);
    }
    return image;
  }
  int w = 0, h = 0, n = 0;
  std::unique_ptr<float, StbFree> data(
      stbi_loadf_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n, 0));
  if (!data)
    return makeError("{}: cannot decode HDR image: {}", path, printable(stbi_failure_reason()));
  if (n < 1 || n > 4) return makeError("{}: {} channels, expected 1 to 4", path, n);
  ImageF file = ImageF::create(w, h, n);
  std::memcpy(file.pixels.data(), data.get(), file.pixels.size() * sizeof(float));
  return channels ? convertChannels(file, channels) : file;
}

Result<ImageF> loadImageF(const std::string& path, int channels, ImageLimits limits) {
  auto bytes = readFile(path);
  if (!bytes) return bytes.error();
  return decodeImageF(*bytes, path, channels, limits);
}

std::vector<uint8_t> encodePnm(const Image8& image) {
  bool gray = image.channels < 3;
  const Image8& src =
      image.channels == (gray ? 1 : 3) ? image : convertChannels(image, gray ? 1 : 3);
  std::string header = fmt::format("P{}\n{} {}\n255\n", gray ? 5 : 6, src.width, src.height);
  std::vector<uint8_t> out(header.begin(), header.end());
  out.insert(out.end(), src.pixels.begin(), src.pixels.end());
  return out;
}

Result<void> savePng(const Image8& image, const std::string& path) {
  std::vector<uint8_t> bytes = encodePng(image);
  if (bytes.empty()) return makeError("{}: PNG encoding failed", path);
  return writeFileAtomic(path, bytes);
}

Result<void> savePnm(const Image8& image, const std::string& path) {
  return writeFileAtomic(path, encodePnm(image));
}

Result<void> saveImage(const Image8& image, const std::string& path) {
  std::string ext = fileExtension(path);
  if (ext == "png") return savePng(image, path);
  if (ext == "ppm") return savePnm(convertChannels(image, 3), path);
  if (ext == "pgm") return savePnm(convertChannels(image, 1), path);
  return makeError("{}: unknown image extension '.{}', expected .png, .ppm or .pgm", path, ext);
}

}  // namespace shadelab
