// PCG32: the reference generator's published output, bounded draws, floats in [0, 1).
#include <gtest/gtest.h>

#include "base/pcg.h"

namespace shadelab {
namespace {

TEST(Pcg32, MatchesTheReferenceImplementation) {
  // pcg32-demo from pcg-c-basic: pcg32_srandom_r(&rng, 42, 54), then pcg32_random_r.
  Pcg32 rng(42, 54);
  const uint32_t expected[] = {0xa15c02b7, 0x7b47f409, 0xba1d3330,
                               0x83d2f293, 0xbfa4784b, 0xcbed606e};
  for (uint32_t e : expected) EXPECT_EQ(rng.nextU32(), e);
}

TEST(Pcg32, FloatsAndBoundsStayInRange) {
  Pcg32 rng(7);
  int counts[5] = {};
  for (int i = 0; i < 10000; ++i) {
    float f = rng.nextFloat();
    ASSERT_GE(f, 0.0f);
    ASSERT_LT(f, 1.0f);
    uint32_t b = rng.nextBounded(5);
    ASSERT_LT(b, 5u);
    ++counts[b];
  }
  for (int c : counts) EXPECT_NEAR(c, 2000, 200);
}

TEST(Pcg32, StreamsDiffer) {
  Pcg32 a(1, 1), b(1, 2);
  EXPECT_NE(a.nextU32(), b.nextU32());
}

}  // namespace
}  // namespace shadelab
