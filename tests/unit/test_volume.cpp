// Shadertoy's volume files (scene/volume.h): the header read as effect.js reads it, and every
// malformed file one line naming it and what was expected.
#include <gtest/gtest.h>

#include "scene/volume.h"
#include "test_support.h"

namespace shadelab {
namespace {

// A header of x, y, z, channels and format, then `texels` bytes.
std::string bin(uint32_t x, uint32_t y, uint32_t z, int channels, int format, size_t texels) {
  std::string b(20, '\0');
  for (int i = 0; i < 4; ++i) {
    b[size_t(4 + i)] = char((x >> (8 * i)) & 0xff);
    b[size_t(8 + i)] = char((y >> (8 * i)) & 0xff);
    b[size_t(12 + i)] = char((z >> (8 * i)) & 0xff);
  }
  b[16] = char(channels);
  b[18] = char(format);
  return b + std::string(texels, '\x40');
}

// Catches the sizes read big-endian or from the wrong bytes, the float format not told apart,
// or a file with too few texels, a bad channel count or format, or an absurd size read (or
// crashing) instead of one line.
TEST(VolumeTest, TheHeaderIsShadertoysAndABadFileIsOneLine) {
  test::TempDir dir;
  auto v = loadShadertoyVolume(dir.write("rgba.bin", bin(3, 2, 260, 4, 0, 3 * 2 * 260 * 4)));
  ASSERT_TRUE(v) << v.error().message;
  EXPECT_EQ(v->width, 3);
  EXPECT_EQ(v->height, 2);
  EXPECT_EQ(v->depth, 260);
  EXPECT_EQ(v->channels, 4);
  EXPECT_FALSE(v->isFloat);
  EXPECT_EQ(v->texels.size(), size_t(3 * 2 * 260 * 4));
  auto f = loadShadertoyVolume(dir.write("float.bin", bin(2, 2, 2, 1, 10, 2 * 2 * 2 * 4)));
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_TRUE(f->isFloat);
  auto error = [&](const std::string& text) {
    auto r = loadShadertoyVolume(dir.write("bad.bin", text));
    return r ? std::string("(no error)") : r.error().message;
  };
  EXPECT_NE(error("BIN").find("bad.bin: 3 bytes: expected Shadertoy's volume"), std::string::npos);
  EXPECT_NE(error(bin(2, 2, 2, 5, 0, 40)).find("5 channels in format 0: expected 1 to 4"),
            std::string::npos);
  EXPECT_NE(error(bin(2, 2, 2, 1, 7, 8)).find("format 7"), std::string::npos);
  EXPECT_NE(error(bin(0, 2, 2, 1, 0, 0)).find("a volume of 0x2x2: expected sides of 1 to 1024"),
            std::string::npos);
  EXPECT_NE(error(bin(2, 2, 2, 1, 10, 8)).find("8 bytes of texels where a 2x2x2 volume"),
            std::string::npos)
      << "floats take 4 bytes";
  Volume grey = greyVolume(0.5f);
  EXPECT_EQ(grey.width * grey.height * grey.depth,
            kGreyVolumeSide * kGreyVolumeSide * kGreyVolumeSide);
  EXPECT_EQ(grey.texels[0], 128);
}

}  // namespace
}  // namespace shadelab
