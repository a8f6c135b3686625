// The viewer's live reference under xvfb-run: it starts over on a camera and a Param change, its
// pictures are the traces of the view on screen, and a custom material is traced with its own
// shader.
#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <thread>

#include "app/viewer.h"
#include "base/color.h"
#include "base/image_io.h"
#include "builtin_support.h"
#include "compare/metrics.h"
#include "explain/shaded_trace.h"
#include "gl/viewer_support.h"
#include "test_support.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

using test::haveDisplay;
using test::scripted;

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

}  // namespace
}  // namespace shadelab
