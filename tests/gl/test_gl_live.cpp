// The scene on screen (live/live_scene.h), as the viewer and the web page drive it: a change that
// fails leaves the scene drawing, a reloaded scene file keeps what the person set and takes the
// file's new defaults, the orbit camera turns about the target.
#include <glm/geometric.hpp>

#include "base/file.h"
#include "demos/common.h"
#include "gl/gl_environment.h"
#include "live/live_scene.h"
#include "test_support.h"

namespace shadelab {
namespace {

class LiveSceneTest : public test::GlTest {
 protected:
  LiveScene live{test::shaderDir(), 1};
  void SetUp() override {
    test::GlTest::SetUp();
    if (!IsSkipped()) {
      ASSERT_TRUE(live.resize({64, 36}));
    }
  }
  Image8 draw() {
    live.pose(0.5f);
    live.render();
    return live.renderer().readback();
  }
};

// Catches a reload that keeps every old value (the file's edited light would never show) or
// forgets what the person set.
TEST_F(LiveSceneTest, AReloadedFileKeepsTheParamsSetAndTakesItsNewDefaults) {
  test::TempDir dir;
  auto text = readTextFile(test::sourcePath("examples/slide23.json"));
  ASSERT_TRUE(text);
  std::string file = dir.path("scene.json");
  ASSERT_TRUE(writeFileAtomic(file, *text));
  ASSERT_TRUE(live.open(file, 0.0f));
  ASSERT_TRUE(live.set("exposure=9", 0.0f));
  auto unchanged = live.reloadChangedSceneFile(0.0f);
  EXPECT_TRUE(unchanged && !*unchanged) << "nothing saved yet";
  std::string dimmer = *text;
  size_t at = dimmer.find("\"color\": [10, 10, 8]");
  ASSERT_NE(at, std::string::npos);
  dimmer.replace(at, 20, "\"color\": [4, 4, 3]");
  ASSERT_TRUE(writeFileAtomic(file, dimmer));
  auto reloaded = live.reloadChangedSceneFile(0.0f);
  ASSERT_TRUE(reloaded) << reloaded.error().message;
  EXPECT_TRUE(*reloaded);
  EXPECT_EQ(live.params().get(kExposure), 9.0f) << "set by the person: kept";
  EXPECT_EQ(live.params().get(lightKeys(0).color), glm::vec3(4, 4, 3)) << "the file's new light";
  EXPECT_EQ(live.scene().lights.at(0).color, glm::vec3(4, 4, 3));
  // A broken save: the error names the file, the scene stays.
  Image8 before = draw();
  ASSERT_TRUE(writeFileAtomic(file, "{\"nodes\": [\n  {\"name\": }\n]}"));
  auto broken = live.reloadChangedSceneFile(0.0f);
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().message.find("scene.json:2:"), std::string::npos)
      << broken.error().message;
  EXPECT_TRUE(draw() == before);
}

// Catches a failed change that leaves half of itself behind.
TEST_F(LiveSceneTest, AChangeThatFailsLeavesTheSceneOnScreen) {
  ASSERT_TRUE(live.open("diffuse", 0.0f));
  Image8 before = draw();
  auto missing = live.set("mesh=" + test::dataPath("obj/does-not-exist.obj"), 0.0f);
  EXPECT_FALSE(missing);
  EXPECT_EQ(live.params().getString("mesh"), "") << "the Params as they were";
  EXPECT_FALSE(live.set("exposure=1e9", 0.0f)) << "out of range";
  EXPECT_TRUE(draw() == before);
  EXPECT_FALSE(live.open("no-such-scene", 0.0f));
  EXPECT_EQ(live.demo().name, "diffuse");
}

// Catches an orbit that drifts off its target or zooms the wrong way.
TEST_F(LiveSceneTest, TheOrbitTurnsAboutTheTargetAndZooms) {
  ASSERT_TRUE(live.open("diffuse", 0.0f));
  glm::vec3 eye = live.params().get(kCameraEye), target = live.params().get(kCameraTarget);
  float distance = glm::distance(eye, target);
  live.orbit({40.0f, -15.0f}, 0.0f);
  live.orbit({25.0f, 0.0f}, 0.0f);  // two moves before a frame: each from the last
  glm::vec3 turned = live.params().get(kCameraEye);
  EXPECT_GT(glm::distance(turned, eye), 0.5f);
  EXPECT_NEAR(glm::distance(turned, target), distance, 1e-4f);
  EXPECT_EQ(live.params().get(kCameraTarget), target);
  live.orbit({0.0f, 0.0f}, 1.0f);
  EXPECT_NEAR(glm::distance(live.params().get(kCameraEye), target), 0.9f * distance, 1e-4f);
}

}  // namespace
}  // namespace shadelab
