// The keys as Shadertoy's keyboard rows (scene/keyboard.h): held, pressed for one frame, toggled
// by each press, released for one frame.
#include <gtest/gtest.h>

#include "scene/keyboard.h"

namespace shadelab {
namespace {

constexpr int kA = 65, kLeft = 37;

// The four rows of one key: held, pressed, toggled, released.
std::array<bool, 4> rowsOf(const KeyRows& rows, int code) {
  return {rows.at(code, 0) == 255, rows.at(code, 1) == 255, rows.at(code, 2) == 255,
          rows.at(code, 3) == 255};
}
using Rows = std::array<bool, 4>;

// Catches a press that lasts past its frame (or a release), a repeat counted as a new press, a
// toggle that does not flip back, or a key's state written under another code.
TEST(KeyboardTest, APressLastsAFrameAndTogglesAHoldStays) {
  Keys keys;
  keys.set(kA, true);
  KeyRows first = keys.frame();
  EXPECT_EQ(rowsOf(first, kA), (Rows{true, true, true, false}));
  EXPECT_EQ(rowsOf(first, kA + 1), (Rows{false, false, false, false}));
  EXPECT_EQ(first.texels[size_t(kA)], 255) << "row 0 first, indexed by the key's code";
  keys.set(kA, true);  // a repeat while held
  EXPECT_EQ(rowsOf(keys.frame(), kA), (Rows{true, false, true, false}));
  keys.set(kA, false);
  EXPECT_EQ(rowsOf(keys.frame(), kA), (Rows{false, false, true, true}));
  EXPECT_EQ(rowsOf(keys.frame(), kA), (Rows{false, false, true, false}));
  keys.set(kA, true);
  EXPECT_EQ(rowsOf(keys.frame(), kA), (Rows{true, true, false, false})) << "toggled back off";
}

// Catches a tap between two frames (down and up before the next) lost, an out-of-range code
// written past the rows, or releaseAll missing a held key.
TEST(KeyboardTest, ATapBetweenFramesIsSeenAndReleaseAllLetsGo) {
  Keys keys;
  keys.set(kLeft, true);
  keys.set(kLeft, false);
  EXPECT_EQ(rowsOf(keys.frame(), kLeft), (Rows{false, true, true, true}));
  keys.set(-1, true);
  keys.set(256, true);
  keys.set(kA, true);
  keys.frame();
  keys.releaseAll();
  KeyRows after = keys.frame();
  EXPECT_EQ(rowsOf(after, kA), (Rows{false, false, true, true}));
  int set = 0;
  for (uint8_t t : after.texels) set += t != 0;
  EXPECT_EQ(set, 3) << "A's toggle and release, Left's toggle, and nothing else";
}

}  // namespace
}  // namespace shadelab
