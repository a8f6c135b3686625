// The viewer's camera control and file watching, and the bench's statistics, without a window.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>

#include "base/file.h"
#include "base/file_watch.h"
#include "base/timing.h"
#include "scene/orbit.h"
#include "test_support.h"

namespace shadelab {
namespace {

TEST(Orbit, RoundTripsACamera) {
  Camera c{.eye = {1.0f, 2.6f, 4.2f}, .target = {0.0f, 0.7f, 0.5f}};
  Orbit o = Orbit::fromCamera(c);
  EXPECT_LT(glm::distance(o.eye(), c.eye), 1e-5f);
  EXPECT_NEAR(o.distance, glm::distance(c.eye, c.target), 1e-5f);
  Camera d = c;
  o.applyTo(d);
  EXPECT_LT(glm::distance(d.eye, c.eye), 1e-5f);
}

TEST(Orbit, RotateKeepsTheTargetAndDistanceAndStopsShortOfThePoles) {
  Orbit o = Orbit::fromCamera({.eye = {0, 0, 5}, .target = {0, 0, 0}});
  o.rotate({300.0f, 0.0f});  // half of a half turn: a quarter turn about y
  EXPECT_LT(glm::distance(o.eye(), glm::vec3(-5, 0, 0)), 1e-4f) << "dragging right orbits left";
  o.rotate({0.0f, -10000.0f});
  EXPECT_LT(o.pitch, 1.5708f);
  EXPECT_NEAR(glm::distance(o.eye(), o.target), 5.0f, 1e-4f);
  EXPECT_TRUE(validateCamera({.eye = o.eye(), .target = o.target}));
}

TEST(Orbit, ZoomPanAndFly) {
  Orbit o = Orbit::fromCamera({.eye = {0, 0, 5}, .target = {0, 0, 0}});
  o.zoom(1.0f);
  EXPECT_NEAR(o.distance, 4.5f, 1e-5f);
  o.zoom(-1.0f);
  EXPECT_NEAR(o.distance, 5.0f, 1e-5f);
  // Pan: dragging right by half the view moves the target left by half the view's width there.
  float half = 5.0f * std::tan(0.5f);
  o.pan({50.0f, 0.0f}, 100.0f, 1.0f);
  EXPECT_NEAR(o.target.x, -half, 1e-4f);
  EXPECT_NEAR(o.distance, 5.0f, 1e-5f);
  glm::vec3 before = o.eye();
  o.fly({0.0f, 0.0f, 2.0f});  // forward, down -z
  EXPECT_LT(glm::distance(o.eye(), before + glm::vec3(0, 0, -2)), 1e-4f);
}

TEST(FileWatch, SeesWritesResizesAndDeletions) {
  test::TempDir dir;
  std::string a = dir.path("a.glsl"), b = dir.path("b.glsl");
  ASSERT_TRUE(writeFileAtomic(a, std::string("one")));
  ASSERT_TRUE(writeFileAtomic(b, std::string("two")));
  FileWatch watch;
  watch.watch({a, b});
  EXPECT_FALSE(watch.changed());
  ASSERT_TRUE(writeFileAtomic(b, std::string("three")));
  EXPECT_TRUE(watch.changed());
  EXPECT_FALSE(watch.changed()) << "reported once";
  std::filesystem::remove(a);
  EXPECT_TRUE(watch.changed());
  ASSERT_TRUE(writeFileAtomic(a, std::string("one")));
  EXPECT_TRUE(watch.changed()) << "back again";
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

TEST(BenchStats, MedianAndSpread) {
  Spread s = summarize({5, 1, 4, 2, 3, 100});
  EXPECT_DOUBLE_EQ(s.median, 3.5);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 100);
  EXPECT_DOUBLE_EQ(s.p10, 1.5);
  EXPECT_LT(s.p90, 100) << "one slow frame moves the 90th percentile only partway";
  EXPECT_DOUBLE_EQ(summarize({}).median, 0);
  EXPECT_DOUBLE_EQ(summarize({7}).p90, 7);
}

}  // namespace
}  // namespace shadelab
