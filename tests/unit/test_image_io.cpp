// Image I/O: round trips through PNG and PNM; broken and oversized files are refused cleanly.
#include <gtest/gtest.h>

#include <filesystem>

#include "base/color.h"
#include "base/file.h"
#include "base/image_io.h"
#include "base/pcg.h"
#include "test_support.h"

namespace shadelab {
namespace {

Image8 noiseImage(int w, int h, int c, uint64_t seed) {
  Image8 image = Image8::create(w, h, c);
  Pcg32 rng(seed);
  for (uint8_t& v : image.pixels) v = uint8_t(rng.nextU32());
  return image;
}

// Input files are checked before they are read: a device could stream forever, a huge file
// would be read whole.
TEST(File, RefusesDevicesAndFilesOverTheLimit) {
  auto device = readFile("/dev/zero");
  ASSERT_FALSE(device);
  EXPECT_NE(device.error().message.find("/dev/zero: not a regular file"), std::string::npos)
      << device.error().message;
  test::TempDir dir;
  std::string path = dir.path("hundred.bin");
  ASSERT_TRUE(writeFileAtomic(path, std::string(100, 'x')));
  auto whole = readFile(path);
  ASSERT_TRUE(whole);
  EXPECT_EQ(whole->size(), 100u);
  auto capped = readFile(path, 10);
  ASSERT_FALSE(capped);
  EXPECT_NE(capped.error().message.find("100 bytes, more than"), std::string::npos)
      << capped.error().message;
}

// Found by scripts/fuzz image: stb_image names an unknown PNG chunk by its four bytes, here
// "\n1 1": the message must stay one line.
TEST(ImageIo, LibraryMessagesStayOneLine) {
  std::vector<uint8_t> bytes = encodePng(Image8::create(1, 1, 3, 9));
  const uint8_t chunk[12] = {0, 0, 0, 0, '\n', '1', ' ', '1', 0, 0, 0, 0};  // empty, any CRC
  bytes.insert(bytes.begin() + 33, chunk, chunk + 12);                      // after IHDR
  auto image = decodeImage8(bytes, "chunk.png");
  ASSERT_FALSE(image);
  EXPECT_EQ(image.error().message.find('\n'), std::string::npos) << image.error().message;
  EXPECT_NE(image.error().message.find("\\x0a1 1 PNG chunk not known"), std::string::npos)
      << image.error().message;
  EXPECT_EQ(printable("a\x1b[31mb\x7f"), "a\\x1b[31mb\\x7f");
}

// Found by scripts/fuzz image: stb_image's own channel conversion of a 16-bit PNM read past
// its buffer; we decode in the file's channels and convert ourselves.
TEST(ImageIo, SixteenBitPnmConvertsChannels) {
  std::string pgm = "P5\n2 1\n65535\n";
  pgm += std::string("\xff\xff\x00\x00", 4);
  auto image = decodeImage8(std::span(reinterpret_cast<const uint8_t*>(pgm.data()), pgm.size()),
                            "wide.pgm", 3);
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_EQ(image->channels, 3);
  EXPECT_EQ(image->pixels, (std::vector<uint8_t>{255, 255, 255, 0, 0, 0}));
}

// Found by scripts/fuzz image: stb_image sized its buffer by what an IDAT chunk claims, 2 GiB
// for a 100-byte file. Chunks must lie inside the file.
TEST(ImageIo, PngChunksMustFitTheFile) {
  auto bytes = readFile(test::dataPath("fuzz/image/png-idat-longer-than-the-file.png"));
  ASSERT_TRUE(bytes);
  auto image = decodeImage8(*bytes, "long.png");
  ASSERT_FALSE(image);
  EXPECT_NE(image.error().message.find("PNG chunk 'IDAT' at byte 152 claims 1417150957 bytes"),
            std::string::npos)
      << image.error().message;
}

TEST(ImageIo, PngRoundTripIsExactForEveryChannelCount) {
  test::TempDir dir;
  for (int c = 1; c <= 4; ++c) {
    Image8 image = noiseImage(37, 19, c, uint64_t(c));
    std::string path = dir.path("round" + std::to_string(c) + ".png");
    ASSERT_TRUE(savePng(image, path));
    auto loaded = loadImage8(path);
    ASSERT_TRUE(loaded) << loaded.error().message;
    EXPECT_EQ(*loaded, image) << c << " channels";
  }
}

TEST(ImageIo, PnmRoundTrip) {
  test::TempDir dir;
  Image8 rgb = noiseImage(13, 7, 3, 9), gray = noiseImage(13, 7, 1, 10);
  ASSERT_TRUE(saveImage(rgb, dir.path("a.ppm")));
  ASSERT_TRUE(saveImage(gray, dir.path("a.pgm")));
  auto a = loadImage8(dir.path("a.ppm")), b = loadImage8(dir.path("a.pgm"));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, rgb);
  EXPECT_EQ(*b, gray);
  auto bytes = readFile(dir.path("a.pgm"));
  ASSERT_TRUE(bytes);
  EXPECT_EQ(std::string(bytes->begin(), bytes->begin() + 2), "P5");
}

TEST(ImageIo, WritesAtomicallyAndReportsUnwritablePaths) {
  test::TempDir dir;
  auto r = savePng(noiseImage(4, 4, 3, 1), dir.path("no-such-folder/x.png"));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("no-such-folder/x.png"), std::string::npos) << r.error().message;
  ASSERT_TRUE(savePng(noiseImage(4, 4, 3, 1), dir.path("x.png")));
  for (auto& entry : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename(), "x.png") << "no temporary file left behind";
  auto bad = saveImage(noiseImage(4, 4, 3, 1), dir.path("x.tiff"));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("expected .png, .ppm or .pgm"), std::string::npos);
}

TEST(ImageIo, LoadsAsRequestedChannelsAndAsLinearFloat) {
  test::TempDir dir;
  Image8 image = Image8::create(2, 1, 3, 0);
  image.pixels = {255, 128, 0, 10, 20, 30};
  ASSERT_TRUE(savePng(image, dir.path("c.png")));
  auto rgba = loadImage8(dir.path("c.png"), 4);
  ASSERT_TRUE(rgba);
  EXPECT_EQ(rgba->channels, 4);
  EXPECT_EQ(rgba->at(0, 0)[3], 255);
  auto f = loadImageF(dir.path("c.png"));
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->at(0, 0)[1], srgb8ToLinear(128), 1e-6f);
}

void expectBadImage(const std::string& file, const std::string& fragment) {
  auto image = loadImage8(test::dataPath("png/" + file));
  ASSERT_FALSE(image) << file << " decoded";
  EXPECT_NE(image.error().message.find(file), std::string::npos) << image.error().message;
  EXPECT_NE(image.error().message.find(fragment), std::string::npos) << image.error().message;
}

TEST(ImageBadInput, TruncatedPng) {
  expectBadImage("truncated.png", "cannot decode");
}
TEST(ImageBadInput, ZeroSizeFile) {
  expectBadImage("zero-size.png", "file is empty");
}
TEST(ImageBadInput, RandomBytes) {
  expectBadImage("random-bytes.png", "not a readable image");
}
TEST(ImageBadInput, HugeHeaderIsRefusedBeforeDecoding) {
  expectBadImage("huge-header.png", "60000x60000, larger than the 16384 px");
}
TEST(ImageBadInput, ZeroDimensions) {
  expectBadImage("zero-dimensions.png", "image");
}
TEST(ImageBadInput, MissingFile) {
  expectBadImage("missing.png", "cannot open");
}

TEST(ImageBadInput, DecodedSizeLimit) {
  Image8 image = noiseImage(64, 64, 3, 3);
  std::vector<uint8_t> png = encodePng(image);
  auto r = decodeImage8(png, "mem.png", 0, {.maxSide = 16384, .maxDecodedBytes = 1000});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("MiB"), std::string::npos) << r.error().message;
}

TEST(Color, SrgbRoundTripsEveryCode) {
  for (int c = 0; c < 256; ++c) EXPECT_EQ(linearToSrgb8(srgb8ToLinear(uint8_t(c))), c);
  EXPECT_NEAR(srgbToLinear(0.5f), 0.21404f, 1e-5f);
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

TEST(Image, ConvertsChannelsByLumaAndKeepsAlpha) {
  Image8 rgba = Image8::create(1, 1, 4);
  rgba.pixels = {255, 0, 0, 128};
  Image8 gray = convertChannels(rgba, 1);
  EXPECT_EQ(gray.pixels[0], 54);  // 0.2126 * 255
  Image8 grayAlpha = convertChannels(rgba, 2);
  EXPECT_EQ(grayAlpha.pixels, (std::vector<uint8_t>{54, 128}));
  Image8 back = convertChannels(grayAlpha, 4);
  EXPECT_EQ(back.pixels, (std::vector<uint8_t>{54, 54, 54, 128}));
  EXPECT_EQ(convertChannels(gray, 3).pixels, (std::vector<uint8_t>{54, 54, 54}));
}

TEST(Image, HalvesInLinearLightForSrgb) {
  Image8 img = Image8::create(2, 1, 3);
  img.pixels = {0, 0, 0, 255, 255, 255};
  Image8 linear = halve(img, false), srgb = halve(img, true);
  ASSERT_EQ(srgb.width, 1);
  EXPECT_EQ(linear.pixels[0], 128);  // the mean of the codes
  EXPECT_EQ(srgb.pixels[0], 188);    // the code of half the light: sRGB(0.5) = 0.735
}

}  // namespace
}  // namespace shadelab

#include <stb_image_write.h>

namespace shadelab {
namespace {

TEST(ImageIo, LoadsJpeg) {
  test::TempDir dir;
  Image8 image = Image8::create(16, 8, 3, 0);
  for (int x = 8; x < 16; ++x)
    for (int y = 0; y < 8; ++y) std::fill_n(image.at(x, y), 3, uint8_t(255));
  ASSERT_TRUE(stbi_write_jpg(dir.path("a.jpg").c_str(), 16, 8, 3, image.pixels.data(), 95));
  auto loaded = loadImage8(dir.path("a.jpg"));
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(loaded->width, 16);
  EXPECT_LT(loaded->at(2, 4)[0], 16);    // lossy, but black stays dark
  EXPECT_GT(loaded->at(13, 4)[0], 240);  // and white stays light
}

TEST(ImageIo, LoadsRadianceHdrAsLinearFloat) {
  // Two flat RGBE pixels, (1, 0.5, 0.25) and (4, 2, 8): each mantissa times 2^(e - 136).
  test::TempDir dir;
  std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n";
  std::vector<uint8_t> bytes(header.begin(), header.end());
  for (uint8_t b : {128, 64, 32, 129, /**/ 64, 32, 128, 132}) bytes.push_back(b);
  ASSERT_TRUE(writeFileAtomic(dir.path("a.hdr"), bytes));
  auto image = loadImageF(dir.path("a.hdr"), 3);
  ASSERT_TRUE(image) << image.error().message;
  ASSERT_EQ(image->width, 2);
  EXPECT_FLOAT_EQ(image->at(0, 0)[0], 1.0f);
  EXPECT_FLOAT_EQ(image->at(0, 0)[1], 0.5f);
  EXPECT_FLOAT_EQ(image->at(0, 0)[2], 0.25f);
  EXPECT_FLOAT_EQ(image->at(1, 0)[0], 4.0f);
  EXPECT_FLOAT_EQ(image->at(1, 0)[2], 8.0f);
}

}  // namespace
}  // namespace shadelab
