// `shadelab view` under xvfb-run: a scripted run's screenshot is the headless render; live
// shader editing keeps the last good program through broken and empty files and recovers; every
// scene opens.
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
#include "explain/shaded_trace.h"
#include "gpu/context.h"
#include "test_support.h"
#include "trace/tracer.h"

#include <chrono>
#include <thread>

namespace shadelab {
namespace {

bool haveDisplay() {
  const char* x = std::getenv("DISPLAY");
  return x && *x;
}

ViewOptions scripted(const std::string& scene, int frames) {
  return {.scene = scene,
          .size = "160x90",
          .shaderDir = test::sourcePath("shaders"),
          .glDebug = true,
          .frames = frames,
          .time = 0.5f,
          .visible = false};
}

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

// What the live reference shows at `spp` for the phong scene with `sets`: the mean of passes
// 0 .. spp - 1, each the trace at 1 spp of its own sequence (ProgressiveTrace's passes).
Image8 referenceAt(const std::vector<std::string>& sets, glm::ivec2 size, int spp) {
  auto scene = test::builtinScene("phong", sets, 0.5f);
  EXPECT_TRUE(scene);
  auto tracer = Tracer::create(*scene);
  EXPECT_TRUE(tracer);
  std::vector<double> sum(size_t(size.x) * size_t(size.y) * 3, 0.0);
  for (int pass = 0; pass < spp; ++pass) {
    auto t =
        (*tracer)->trace({.width = size.x, .height = size.y, .spp = 1, .sequence = uint64_t(pass)});
    EXPECT_TRUE(t);
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += double(t->linear.pixels[i]);
  }
  Image8 image = Image8::create(size.x, size.y, 3);
  for (size_t i = 0; i < sum.size(); ++i)
    image.pixels[i] = linearToSrgb8(float(sum[i] / double(spp)));
  return image;
}

// A reference picture is the trace of its view at its spp, and not the previous view's.
void expectTheViewsTrace(const Viewer::Reference& r, const Viewer::Reference* previous,
                         const std::vector<std::string>& view, glm::ivec2 size, size_t i) {
  EXPECT_GT(r.raysPerSecond, 0.0);
  EXPECT_GT(r.firstSeconds, 0.0);
  EXPECT_TRUE(r.image == referenceAt(view, size, r.spp))
      << "view " << i + 1 << " at " << r.spp << " spp is not the trace of the view on screen";
  if (previous) {
    EXPECT_FALSE(r.image == previous->image) << "view " << i + 1;
  }
}

// The live reference (R): the tracer refines the view on screen pass by pass, and starts over
// from 1 spp when the camera moves (posed as a drag poses it, no rebuild) and when a Param
// changes; every picture it shows is the trace of the view on screen at its spp; R's third
// picture, the FLIP map, is FLIP of the raster against it. Catches a reference that keeps
// refining the old view after a camera move or a Param change, one of another view, a mean that
// leaves a pass out, or a map of other pictures.
// A view's reference as the viewer showed it, and the raster then.
struct SeenReference {
  Viewer::Reference reference;
  Image8 raster;
};

TEST(Viewer, TheLiveReferenceStartsOverOnACameraAndAParamChange) {
  if (!haveDisplay()) GTEST_SKIP() << "no display (run under xvfb-run)";
  const glm::ivec2 size(96, 54);
  ViewOptions o = scripted("phong", 600);
  o.size = "96x54";
  o.reference = true;
  const std::vector<std::vector<std::string>> views = {
      {}, {"camera.eye=3,2.5,6"}, {"camera.eye=3,2.5,6", "light0.color=2,9,2"}};
  std::vector<SeenReference> seen;
  std::optional<Viewer::Reference> flipped;  // R twice more: the FLIP map of the last view
  std::optional<Viewer::Reference> last;     // the reference again: what the screenshot shows
  test::TempDir dir;
  o.screenshot = dir.path("shown.png");
  o.afterFrame = [&](Viewer& v, int) {
    auto r = v.reference();
    size_t phase = seen.size();
    if (phase == 3) {
      if (flipped) {
        last = r;
        v.close();
      } else if (r && r->flip >= 0.0f) {
        flipped = *r;
        v.show(Viewer::Picture::Reference);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      return;
    }
    if (!r || r->view != phase + 1 || r->spp < 2) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      return;
    }
    seen.push_back({*r, v.readback()});
    // The next change: the camera, then a Param; after the third view, the FLIP map.
    if (seen.size() < 3) {
      EXPECT_TRUE(v.set(views[seen.size()].back()));
    }
    if (seen.size() == 3) v.show(Viewer::Picture::Flip);
  };
  auto viewer = Viewer::open(o);
  ASSERT_TRUE(viewer) << viewer.error().message;
  ASSERT_TRUE((*viewer)->run());
  ASSERT_EQ(seen.size(), 3u) << "the reference did not start over on each change";
  for (size_t i = 0; i < seen.size(); ++i)
    expectTheViewsTrace(seen[i].reference, i > 0 ? &seen[i - 1].reference : nullptr, views[i], size,
                        i);
  // The map's mean is FLIP's, the raster of the view against its reference at the spp shown.
  ASSERT_TRUE(flipped) << "no FLIP map";
  auto flip = computeFlip(referenceAt(views[2], size, flipped->flipSpp), seen[2].raster);
  ASSERT_TRUE(flip);
  EXPECT_EQ(flipped->flip, flip->mean);
  EXPECT_GT(flip->mean, 0.0f);
  // The screenshot (F12's, or --screenshot's) is the picture shown: the reference, not the raster.
  ASSERT_TRUE(last);
  auto shot = loadImage8(o.screenshot, 3);
  ASSERT_TRUE(shot) << shot.error().message;
  EXPECT_TRUE(*shot == last->image) << "the screenshot is not the reference shown";
  (*viewer).reset();
}

// Catches a live reference that traces a custom material as a built-in technique, or shades
// its hits otherwise than `trace` does: the toon example's first reference picture is the trace
// at 1 spp with its own shader (explain/shaded_trace.h) byte for byte, and not its trace as Phong.
TEST(Viewer, TheLiveReferenceShadesACustomMaterialWithItsOwnShader) {
  if (!haveDisplay()) GTEST_SKIP() << "no display (run under xvfb-run)";
  const glm::ivec2 size(96, 54);
  ViewOptions o = scripted(test::sourcePath("examples/toon.json"), 600);
  o.size = "96x54";
  o.reference = true;
  std::optional<Viewer::Reference> first;
  o.afterFrame = [&](Viewer& v, int) {
    if (auto r = v.reference(); r && r->spp >= 1) {
      first = *r;
      v.close();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  };
  auto viewer = Viewer::open(o);
  ASSERT_TRUE(viewer) << viewer.error().message;
  ASSERT_TRUE((*viewer)->run());
  (*viewer).reset();
  ASSERT_TRUE(first) << "no reference picture";
  auto scene = test::builtinScene(test::sourcePath("examples/toon.json"), {}, 0.5f);
  ASSERT_TRUE(scene);
  TraceDesc desc{.width = size.x, .height = size.y, .spp = 1};
  auto own = traceShaded(*scene, desc, test::sourcePath("shaders"));
  ASSERT_TRUE(own) << own.error().message;
  Image8 shown = first->spp == 1 ? first->image : Image8{};
  if (first->spp == 1) {
    EXPECT_TRUE(shown == own->image) << "the reference is not the trace with the toon shader";
  }
  for (Material& m : scene->materials) m.traceAs = Technique::Phong;
  auto phong = traceScene(*scene, desc);
  ASSERT_TRUE(phong);
  EXPECT_FALSE(first->image == phong->image) << "the reference traced the toon shader as Phong";
  auto flip = computeFlip(own->image, first->image);
  ASSERT_TRUE(flip);
  EXPECT_LT(flip->mean, 0.1f);  // a later pass: the same picture, less noisy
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
