// `shadelab view` under xvfb-run: a scripted run's screenshot is the headless render; live
// shader editing keeps the last good program through broken and empty files and recovers; every
// scene opens; the probe. The live reference's: test_viewer_reference.cpp.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "app/viewer.h"
#include "base/color.h"
#include "base/file.h"
#include "base/image_io.h"
#include "builtin/scene_spec.h"
#include "builtin_support.h"
#include "compare/metrics.h"
#include "explain/probe_shaded.h"
#include "explain/shaded_trace.h"
#include "gl/viewer_support.h"
#include "gpu/context.h"
#include "test_support.h"
#include "trace/tracer.h"

#include <chrono>
#include <thread>

namespace shadelab {
namespace {

using test::haveDisplay;
using test::scripted;

TEST(Viewer, ScriptedScreenshotIsTheHeadlessRender) {
  if (!haveDisplay()) GTEST_SKIP() << "no display (run under xvfb-run)";
  test::TempDir dir;
  ViewOptions o = scripted("diffuse", 5);
  o.size = "320x180";
  o.screenshot = dir.path("view.png");
  ASSERT_EQ(runView(o), 0);
  auto shot = loadImage8(o.screenshot, 3);
  ASSERT_TRUE(shot) << shot.error().message;

  auto context = createHeadlessContext({.debug = true});
  ASSERT_TRUE(context) << context.error().message;
  auto scene = test::builtinScene("diffuse", {}, 0.5f);
  ASSERT_TRUE(scene);
  auto headless = test::renderScene(
      *scene, {.shaderDir = test::sourcePath("shaders"), .width = 320, .height = 180});
  ASSERT_TRUE(headless);
  ASSERT_EQ(shot->pixels.size(), headless->pixels.size());
  long total = 0;
  for (size_t i = 0; i < shot->pixels.size(); ++i)
    total += std::abs(int(shot->pixels[i]) - int(headless->pixels[i]));
  // The same driver renders both; a GPU's window and EGL paths might round differently.
  EXPECT_LE(double(total) / double(shot->pixels.size()), 0.5) << "mean difference per value";
}

// Frame by frame: break diffuse.frag, make it green, empty it, restore it. Each edit is written
// after a frame and picked up before the next one is drawn.
TEST(Viewer, LiveShaderEditingKeepsTheLastGoodProgramAndRecovers) {
  if (!haveDisplay()) GTEST_SKIP() << "no display (run under xvfb-run)";
  test::TempDir dir;
  std::filesystem::copy(test::sourcePath("shaders"), dir.path("shaders"),
                        std::filesystem::copy_options::recursive);
  std::string frag = dir.path("shaders/diffuse.frag");
  auto original = readTextFile(frag);
  ASSERT_TRUE(original);
  const std::string green =
      "#version 330 core\nout vec4 outputColor;\nvoid main() { outputColor = vec4(0, 1, 0, 1); }\n";

  ViewOptions o = scripted("diffuse", 9);
  o.shaderDir = dir.path("shaders");
  Image8 first;
  std::vector<std::string> log;
  auto centre = [](const Image8& image) {
    const uint8_t* p = image.at(image.width / 2, image.height * 5 / 6);  // the floor
    return glm::ivec3(p[0], p[1], p[2]);
  };
  o.afterFrame = [&](Viewer& v, int frame) {
    Image8 image = v.readback();
    switch (frame) {
      case 0:
        first = image;
        ASSERT_TRUE(writeFileAtomic(frag, std::string("#version 330 core\nvoid main() {\n")));
        break;
      case 1:
        EXPECT_NE(v.shaderError().find("diffuse.frag:"), std::string::npos) << v.shaderError();
        EXPECT_TRUE(image == first) << "a broken file leaves the last good picture";
        ASSERT_TRUE(writeFileAtomic(frag, green));
        break;
      case 2:
        EXPECT_EQ(v.shaderError(), "") << "fixed: the error goes away";
        EXPECT_EQ(centre(image), glm::ivec3(0, 255, 0)) << "and the edit shows";
        ASSERT_TRUE(writeFileAtomic(frag, std::string()));
        break;
      case 3:
        EXPECT_NE(v.shaderError().find("empty"), std::string::npos) << v.shaderError();
        EXPECT_EQ(centre(image), glm::ivec3(0, 255, 0)) << "an empty file is a broken one";
        ASSERT_TRUE(writeFileAtomic(frag, *original));
        break;
      case 4:
        EXPECT_EQ(v.shaderError(), "");
        EXPECT_TRUE(image == first) << "restored: the original picture";
        break;
      default:
        break;
    }
  };
  EXPECT_EQ(runView(o), 0);
}

TEST(Viewer, EverySceneOpens) {
  if (!haveDisplay()) GTEST_SKIP() << "no display (run under xvfb-run)";
  for (const SceneSpec& d : builtinScenes()) EXPECT_EQ(runView(scripted(d.name, 2)), 0) << d.name;
  for (const char* file : {"examples/toon.json", "examples/models.json"})
    EXPECT_EQ(runView(scripted(test::sourcePath(file), 2)), 0) << file;
}

// A scene file saved while the window is open: a broken save keeps the last good scene and says
// why; the next good save shows.
TEST(Viewer, SavingTheSceneFileReloadsItAndKeepsTheLastGoodScene) {
  if (!haveDisplay()) GTEST_SKIP() << "no display (run under xvfb-run)";
  test::TempDir dir;
  auto original = readTextFile(test::sourcePath("examples/slide23.json"));
  ASSERT_TRUE(original);
  std::string file = dir.path("scene.json");
  ASSERT_TRUE(writeFileAtomic(file, *original));
  std::string red = *original;
  size_t at = red.find("\"color\": [0.8, 0.8, 0.8]");
  ASSERT_NE(at, std::string::npos);
  red.replace(at, 24, "\"color\": [0.9, 0.05, 0.05]");
  Image8 first;
  ViewOptions o = scripted(file, 5);
  o.afterFrame = [&](Viewer& v, int frame) {
    Image8 image = v.readback();
    if (frame == 0) {
      first = image;
      ASSERT_TRUE(writeFileAtomic(file, std::string("{\"nodes\": [\n  {\"name\": }\n]}")));
    } else if (frame == 1) {
      EXPECT_NE(v.sceneError().find("scene.json:2:"), std::string::npos) << v.sceneError();
      EXPECT_TRUE(image == first) << "a broken save leaves the last good scene";
      ASSERT_TRUE(writeFileAtomic(file, red));
    } else if (frame == 2) {
      EXPECT_EQ(v.sceneError(), "") << "fixed: the error goes away";
      EXPECT_FALSE(image == first) << "and the red teapot shows";
    }
  };
  EXPECT_EQ(runView(o), 0);
}

// Catches the viewer's probe reading another pixel than the one asked (rows from the bottom,
// a window-sized picture) or another scene than the one on screen: its terms are the headless
// probe's of the same scene and pixel, its raster value the viewer's own picture there.
TEST(Viewer, ProbingAPixelGivesItsTermsAndItsValue) {
  if (!haveDisplay()) GTEST_SKIP() << "no display (run under xvfb-run)";
  ViewOptions o = scripted("diffuse", 1);
  std::optional<Viewer::Probe> probed;
  Image8 picture;
  std::string error;
  o.afterFrame = [&](Viewer& v, int) {
    auto p = v.probe({80, 70});  // the floor in front of the teapot
    if (!p) error = p.error().message;
    if (p) probed = *p;
    picture = v.readback();
    auto outside = v.probe({160, 3});
    if (outside) error = "a pixel outside the picture was probed";
  };
  auto viewer = Viewer::open(o);
  ASSERT_TRUE(viewer) << viewer.error().message;
  ASSERT_TRUE((*viewer)->run());
  ASSERT_TRUE(probed) << error;
  EXPECT_EQ(error, "");
  auto scene = test::builtinScene("diffuse", {}, 0.5f);
  ASSERT_TRUE(scene);
  auto want = probePixel(*scene, 160, 90, 80, 70);
  ASSERT_TRUE(want);
  EXPECT_TRUE(probed->terms.hit);
  EXPECT_EQ(probed->terms.node, want->node);
  EXPECT_EQ(probed->terms.position, want->position);
  ASSERT_EQ(probed->terms.lights.size(), want->lights.size());
  EXPECT_EQ(probed->terms.lights[0].nDotL, want->lights[0].nDotL);
  const uint8_t* px = picture.at(80, 70);
  EXPECT_EQ(probed->raster, glm::ivec3(px[0], px[1], px[2]));
  EXPECT_EQ(describeProbe(probed->terms).front().rfind("node 'floor'", 0), 0u);
}

// Catches a viewer probe that explains a custom material with the C++ Lambert terms: on the toon
// teapot its light's brdf is the shader's, as the command line's probe gives it.
TEST(Viewer, ProbingACustomMaterialGivesItsShadersBrdf) {
  if (!haveDisplay()) GTEST_SKIP() << "no display (run under xvfb-run)";
  ViewOptions o = scripted(test::sourcePath("examples/toon.json"), 1);
  std::optional<Viewer::Probe> probed;
  std::string error;
  o.afterFrame = [&](Viewer& v, int) {
    auto p = v.probe({80, 50});  // the teapot
    if (!p) error = p.error().message;
    if (p) probed = *p;
  };
  auto viewer = Viewer::open(o);
  ASSERT_TRUE(viewer) << viewer.error().message;
  ASSERT_TRUE((*viewer)->run());
  (*viewer).reset();
  ASSERT_TRUE(probed) << error;
  auto scene = test::builtinScene(test::sourcePath("examples/toon.json"), {}, 0.5f);
  ASSERT_TRUE(scene);
  auto want = probePixel(*scene, 160, 90, 80, 50);
  ASSERT_TRUE(want);
  ASSERT_TRUE(probeOwnShader(*scene, test::sourcePath("shaders"), {160, 90}, {80, 50}, *want));
  EXPECT_EQ(probed->terms.node, "teapot");
  ASSERT_TRUE(want->ownShader && probed->terms.ownShader);
  ASSERT_EQ(probed->terms.lights.size(), want->lights.size());
  EXPECT_EQ(probed->terms.lights[0].brdf, want->lights[0].brdf);
  EXPECT_NE(probed->terms.lights[0].brdf, probed->terms.lights[0].diffuse);
}

// Catches the viewer's watch reading another pixel or program than the probe's: --watch of
// diffuse.frag's `dist` at the probed floor pixel is that point's distance to the light.
TEST(Viewer, AWatchedExpressionIsReadAtTheProbedPixel) {
  if (!haveDisplay()) GTEST_SKIP() << "no display (run under xvfb-run)";
  ViewOptions o = scripted("diffuse", 1);
  std::string file = test::sourcePath("shaders/diffuse.frag");
  auto text = readTextFile(file);
  ASSERT_TRUE(text);
  size_t at = text->find("float dist = length(L);");
  ASSERT_NE(at, std::string::npos);
  int line = 1 + int(std::count(text->begin(), text->begin() + long(at), '\n'));
  o.watch = fmt::format("{}:{}:dist", file, line);
  std::optional<Viewer::Probe> probed;
  o.afterFrame = [&](Viewer& v, int) {
    if (auto p = v.probe({80, 70})) probed = *p;
  };
  auto viewer = Viewer::open(o);
  ASSERT_TRUE(viewer) << viewer.error().message;
  ASSERT_TRUE((*viewer)->run());
  ASSERT_TRUE(probed);
  EXPECT_EQ(probed->watchError, "");
  EXPECT_EQ(probed->watchedComponents, 1);
  auto scene = test::builtinScene("diffuse", {}, 0.5f);
  ASSERT_TRUE(scene);
  float want = glm::length(scene->lights[0].position - probed->terms.position);
  EXPECT_NEAR(probed->watched.x, want, 2e-3f * want);
}

TEST(Viewer, BadOptionsAreErrorsBeforeAnyWindow) {
  ViewOptions o = scripted("nope", 1);
  auto v = Viewer::open(o);
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().message.find("unknown scene 'nope'"), std::string::npos);
  o = scripted("diffuse", 0);
  o.screenshot = "x.png";
  v = Viewer::open(o);
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().message.find("--screenshot needs --frames"), std::string::npos);
  o = scripted("diffuse", 1);
  o.size = "big";
  v = Viewer::open(o);
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().message.find("WIDTHxHEIGHT"), std::string::npos);
  o = scripted("diffuse", 1);
  o.watch = "dist";
  v = Viewer::open(o);
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().message.find("expected FILE:LINE:EXPR"), std::string::npos);
}

}  // namespace
}  // namespace shadelab
