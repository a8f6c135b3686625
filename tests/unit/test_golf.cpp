// The title slide's 2D tracer, byte for byte.
#include <gtest/gtest.h>

#include "base/file.h"
#include "test_support.h"
#include "trace/golf.h"

namespace shadelab {
namespace {

// tests/data/golf/golf-node.pgm was made with Node.js 20.20 from the slide's program as it is
// in docs/references.md (229 bytes, the PDF's stray spaces removed):
//   node golf.js > tests/data/golf/golf-node.pgm
// md5 bc4e44414a7cba9de7030e5887b7a51a, 6401 lines.
TEST(Golf, MatchesTheSlidesProgramByteForByte) {
  auto expected = readTextFile(test::dataPath("golf/golf-node.pgm"));
  ASSERT_TRUE(expected) << expected.error().message;
  std::string got = golfPgm(80);
  ASSERT_EQ(got.size(), expected->size());
  EXPECT_TRUE(got == *expected) << "first difference at byte "
                                << std::mismatch(got.begin(), got.end(), expected->begin()).first -
                                       got.begin();
}

TEST(Golf, OtherSizesShowTheSameScene) {
  Image8 small = traceGolf(80), big = traceGolf(160);
  ASSERT_EQ(big.width, 160);
  // Each 2x2 block of the larger image centers near a pixel of the slide's: most agree closely.
  int close = 0;
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x)
      close += std::abs(int(*small.at(x, y)) - int(*big.at(2 * x, 2 * y))) <= 8;
  EXPECT_GT(close, 80 * 80 * 9 / 10);
}

}  // namespace
}  // namespace shadelab
