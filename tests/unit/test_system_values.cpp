// System values (scene/system_values.h): names parsed with their light or channel, slips answered
// with the nearest name, and the frame inputs as Shadertoy defines them (iMouse's signs over a
// click, iDate's fields).
#include <gtest/gtest.h>

#include <cstdlib>
#include <ctime>

#include "scene/system_values.h"

namespace shadelab {
namespace {

TEST(SystemValues, NamesCarryTheirLightOrChannel) {
  auto each = parseFeed("lights[].color");
  ASSERT_TRUE(each);
  EXPECT_EQ(each->value, SystemValue::LightColor);
  EXPECT_TRUE(each->eachLight);
  auto one = parseFeed("light2.position");
  ASSERT_TRUE(one);
  EXPECT_EQ(one->value, SystemValue::LightPosition);
  EXPECT_EQ(one->light, 2);
  auto channel = parseFeed("channel3.resolution");
  ASSERT_TRUE(channel);
  EXPECT_EQ(channel->value, SystemValue::ChannelResolution);
  EXPECT_FALSE(channel->eachLight);
  EXPECT_EQ(channel->light, 3);
  auto perChannel = parseFeed("channels[].resolution");
  ASSERT_TRUE(perChannel);
  EXPECT_TRUE(perChannel->eachLight);
  auto number = parseFeed("0.5");
  ASSERT_TRUE(number);
  EXPECT_EQ(number->value, SystemValue::Constant);
  EXPECT_EQ(number->constant, 0.5f);
  auto slip = parseFeed("light0.positon");
  ASSERT_FALSE(slip);
  EXPECT_EQ(slip.error().message,
            "'light0.positon' is not a system value: did you mean light0.position?");
}

// Catches iMouse's xy not following a held button (or following a released one), zw not where
// it went down, z not negative once up, w positive past the click frame.
TEST(SystemValues, ShadertoyMouseOverAClick) {
  glm::vec4 m(0.0f);
  m = nextShadertoyMouse(m, false, false, {5, 6});
  EXPECT_EQ(m, glm::vec4(0, 0, -0.0f, -0.0f)) << "no click yet: nothing moves";
  m = nextShadertoyMouse(m, false, true, {10, 20});
  EXPECT_EQ(m, glm::vec4(10, 20, 10, 20)) << "the click frame";
  m = nextShadertoyMouse(m, true, true, {12, 25});
  EXPECT_EQ(m, glm::vec4(12, 25, 10, -20)) << "dragging";
  m = nextShadertoyMouse(m, true, false, {40, 40});
  EXPECT_EQ(m, glm::vec4(12, 25, -10, -20)) << "let go: xy stay where it was released";
  m = nextShadertoyMouse(m, false, true, {3, 4});
  EXPECT_EQ(m, glm::vec4(3, 4, 3, 4)) << "a second click";
}

// Catches the pointer's y counted from the top, or a window scaled to a picture of another size
// (a HiDPI framebuffer) not scaled.
TEST(SystemValues, TheMouseIsAPictureSPixelFromTheBottomLeft) {
  EXPECT_EQ(mousePixel({700.4f, 350.0f}, {800, 450}, {800, 450}), glm::vec2(700, 100));
  EXPECT_EQ(mousePixel({0.2f, 449.9f}, {800, 450}, {800, 450}), glm::vec2(0, 0));
  EXPECT_EQ(mousePixel({400, 100}, {800, 450}, {1600, 900}), glm::vec2(800, 700));
}

TEST(SystemValues, ShadertoyDateIsLocalYearMonthFromZeroDaySeconds) {
  const char* tz = std::getenv("TZ");
  std::string saved = tz ? tz : "";
  setenv("TZ", "UTC", 1);
  tzset();
  // 2026-12-18 14:37:49 UTC.
  glm::vec4 d = shadertoyDate(std::time_t(1797604669), 0.25f);
  EXPECT_EQ(d, glm::vec4(2026, 11, 18, 14 * 3600 + 37 * 60 + 49 + 0.25f));
  if (tz)
    setenv("TZ", saved.c_str(), 1);
  else
    unsetenv("TZ");
  tzset();
}

}  // namespace
}  // namespace shadelab
