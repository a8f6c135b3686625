// The rasterizer against the reference tracer on the same scenes: where both compute the same
// equations (direct lighting without shadows, sky reflections, a planar mirror) FLIP stays below
// a threshold set from measurement; a tracer without specular, or without the mirror, fails it.
#include "base/color.h"
#include "builtin/scene_spec.h"
#include "builtin_support.h"
#include "compare/metrics.h"
#include "gl/gl_environment.h"
#include "scene/shapes.h"
#include "trace/probe.h"
#include "trace/shading.h"
#include "trace/stepped.h"
#include "trace/tracer.h"
#include "trace/world.h"

#include <glm/matrix.hpp>

namespace shadelab {
namespace {

constexpr int kWidth = 320, kHeight = 180;

struct Pair {
  Image8 raster, traced;
  float flip = 1.0f;
};

Pair renderBoth(const Scene& raster, const Scene& traced) {
  Pair p;
  auto r = test::renderScene(raster,
                             {.shaderDir = test::shaderDir(), .width = kWidth, .height = kHeight});
  EXPECT_TRUE(r) << r.error().message;
  auto t = traceScene(traced, {.width = kWidth, .height = kHeight, .spp = 16});
  EXPECT_TRUE(t) << t.error().message;
  if (!r || !t) return p;
  p.raster = *r;
  p.traced = t->image;
  auto f = computeFlip(p.traced, p.raster);
  EXPECT_TRUE(f);
  p.flip = f ? f->mean : 1.0f;
  return p;
}

Scene spec(const std::string& name, const std::vector<std::string>& sets = {}) {
  auto scene = test::builtinScene(name, sets, 0.5f);
  EXPECT_TRUE(scene) << scene.error().message;
  return scene ? *scene : Scene();
}

// Measured (llvmpipe, 4x MSAA against 16 spp): diffuse 0.016, phong 0.020, mirror 0.020; the
// differences are antialiasing and texture filtering (mipmaps against supersampling).
constexpr float kThreshold = 0.03f;

class TraceTest : public test::GlTest {};

// Catches any shading bug that makes diffuse or phong differ from the independent CPU tracer (FLIP
// < 0.03), on any driver: a term dropped, a wrong falloff, a vector in the wrong space.
TEST_F(TraceTest, DirectLightingAgreesWithTheRasterizer) {
  for (const char* name : {"diffuse", "phong"}) {
    Scene scene = spec(name);
    Pair p = renderBoth(scene, scene);
    EXPECT_LT(p.flip, kThreshold) << name;
  }
}

// Shadows on in both: the rasterizer's shadow maps against the tracer's shadow rays. Measured
// (llvmpipe, 320x180, 4x MSAA against 16 spp): diffuse 0.018, phong 0.022, scenegraph 0.017,
// mirror 0.019 (its reflected pass looks its points up in the maps too). Without the maps the
// raster alone lacks them and every difference grows (phong's to 0.052, past the bound).
constexpr float kShadowThreshold = 0.03f;

// Catches shadows, or any shading, differing from the tracer's in diffuse, phong, scenegraph and
// mirror.
TEST_F(TraceTest, ShadowsAgreeWithTheTracer) {
  for (const char* name : {"diffuse", "phong", "scenegraph", "mirror"}) {
    Scene scene = spec(name, {"shadows=true"});
    Pair p = renderBoth(scene, scene);
    EXPECT_LT(p.flip, kShadowThreshold) << name;
    Scene unshadowed = scene;
    unshadowed.shadows = false;
    Pair q = renderBoth(unshadowed, scene);
    EXPECT_GT(q.flip, p.flip) << name << ": the raster without its shadows";
    if (std::string(name) == "phong") {
      EXPECT_GT(q.flip, kShadowThreshold) << "and it fails";
    }
    std::printf("%s with shadows: FLIP %.4f; the raster without them: %.4f\n", name, p.flip,
                q.flip);
  }
}

// The other scenes with shadows on, and soft shadows, each with its own bound: where the
// rasterizer fakes (envmap's reflections, fur's blended shells) the pictures differ without
// shadows too. Measured (llvmpipe, as above): envmap 0.027, normalmap 0.027, fur 0.073; soft
// shadows — a spot of radius 0.3 over diffuse's teapot 0.015, phong's three lights of radius
// 0.25 0.022, scenegraph's sun of 0.05 rad 0.021. (Over the whole picture a penumbra weighs
// little — the raster's hard shadows score within 0.001 of its soft ones — so the penumbra
// itself is held to the geometry by SoftShadowTest in test_gl_shadows.cpp.)
// Catches any scene's shading or shadows differing from the tracer's, each within its bound.
TEST_F(TraceTest, EveryScenesShadowsAgreeWithTheTracer) {
  struct Case {
    const char* name;
    std::vector<std::string> sets;
    float bound;
  };
  const std::vector<Case> cases = {
      {"envmap", {}, 0.035f},
      {"normalmap", {}, 0.035f},
      {"fur", {}, 0.09f},
      {"diffuse",
       {"light0.type=spot", "light0.pos=3,6,2", "light0.direction=-0.42,-0.85,-0.3",
        "light0.angle=0.6", "light0.radius=0.3"},
       0.03f},
      {"phong", {"light0.radius=0.25", "light1.radius=0.25", "light2.radius=0.25"}, 0.035f},
      {"scenegraph",
       {"light0.type=directional", "light0.color=0.15,0.15,0.12", "light0.direction=0.9,-0.6,-0.25",
        "light0.radius=0.05"},
       0.03f},
  };
  for (const Case& c : cases) {
    std::vector<std::string> sets = c.sets;
    sets.push_back("shadows=true");
    Scene scene = spec(c.name, sets);
    Pair p = renderBoth(scene, scene);
    EXPECT_LT(p.flip, c.bound) << c.name;
    std::printf("%s %s with shadows: FLIP %.4f (bound %.3f)\n", c.name,
                c.sets.empty() ? "" : c.sets.back().c_str(), p.flip, c.bound);
  }
}

// Shows the FLIP bound sees a specular term missing (here in the tracer).
TEST_F(TraceTest, ATracerWithoutSpecularFailsIt) {
  Scene scene = spec("phong");
  Scene dropped = scene;
  for (Material& m : dropped.materials) m.specular = glm::vec3(0.0f);  // the tracer's term, gone
  Pair p = renderBoth(scene, dropped);
  EXPECT_GT(p.flip, kThreshold) << "specular dropped: FLIP " << p.flip;
}

// A mirror sphere alone in the sky: the environment map is exact here (nothing else to reflect).
// Catches envmap's R, its cube-map lookup or its Fresnel differing from the tracer's reflected
// rays.
TEST_F(TraceTest, SkyReflectionMatchesTheEnvironmentMap) {
  Scene s;
  s.environment = createSky({.size = 128});
  s.root.add({.name = "ball",
              .mesh = s.addMesh(createSphere({.slices = 128, .stacks = 64})),
              .material = s.addMaterial({.technique = Technique::EnvironmentMap,
                                         .color = glm::vec3(0.0f),
                                         .reflectivity = 1.0f})});
  s.camera = {.eye = {0.0f, 0.4f, 3.0f}, .target = {0.0f, 0.0f, 0.0f}, .fovY = 0.9f};
  Pair p = renderBoth(s, s);
  EXPECT_LT(p.flip, kThreshold);
}

// Catches the mirror's reflection or blending (F vs 1 - F) differing from the tracer's, and shows
// the bound sees a missing reflection.
TEST_F(TraceTest, PlanarMirrorAgreesAndAMissingReflectionFails) {
  Scene scene = spec("mirror");
  Pair p = renderBoth(scene, scene);
  EXPECT_LT(p.flip, kThreshold);
  Scene dull = scene;
  for (Material& m : dull.materials)
    if (m.technique == Technique::PlanarMirror) m.reflectivity = 0.0f;
  Pair q = renderBoth(scene, dull);
  EXPECT_GT(q.flip, kThreshold) << "no reflection in the tracer: FLIP " << q.flip;
}

// Catches a scene the tracer cannot trace. CPU only.
TEST(Tracer, TracesEveryScene) {
  for (const SceneSpec& d : builtinScenes()) {
    auto t = traceScene(spec(d.name), {.width = 32, .height = 18, .spp = 1});
    ASSERT_TRUE(t) << d.name << ": " << t.error().message;
    EXPECT_GE(t->rays, uint64_t(32 * 18)) << d.name << ": a camera ray per pixel at least";
  }
}

// Catches a race or thread-dependent sampling in the tracer.
TEST(Tracer, SameImageForAnyThreadCount) {
  Scene scene = spec("envmap");
  auto one = traceScene(scene, {.width = 64, .height = 36, .spp = 4, .threads = 1});
  auto two = traceScene(scene, {.width = 64, .height = 36, .spp = 4, .threads = 2});
  ASSERT_TRUE(one && two);
  EXPECT_TRUE(one->image == two->image);
  EXPECT_TRUE(one->linear == two->linear);
  EXPECT_GT(one->rays, uint64_t(64 * 36 * 4));
}

// Catches several passes at once (the live reference's, once past its first pictures) that
// differ from the passes one by one: a sequence's seeds, its order in the sum, a lost pass.
TEST(Tracer, SequencesAtOnceAreTheirPassesSummed) {
  Scene scene = spec("envmap");
  auto tracer = Tracer::create(scene);
  ASSERT_TRUE(tracer);
  const int w = 48, h = 27;
  std::vector<double> apart(size_t(w * h * 3), 0.0), together(apart.size(), 0.0);
  for (uint64_t q = 5; q < 9; ++q) {
    auto t = (*tracer)->trace({.width = w, .height = h, .spp = 1, .sequence = q});
    ASSERT_TRUE(t);
    for (size_t i = 0; i < apart.size(); ++i) apart[i] += double(t->linear.pixels[i]);
  }
  auto t = (*tracer)->trace(
      {.width = w, .height = h, .spp = 1, .sequence = 5, .sequences = 4, .sum = together.data()});
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_TRUE(apart == together);
  EXPECT_EQ(t->cameraRays, uint64_t(w * h * 4));
}

// Catches a live reference that rebuilds its world on every camera move (half the viewer's
// frame rate while the camera moved), or keeps a world the geometry has left: a camera move and
// a material's Param keep it, and trace what a new tracer traces; a node moved does not.
TEST(Tracer, ACameraMoveKeepsTheWorldAndAMovedNodeDoesNot) {
  Scene scene = spec("phong");
  auto tracer = Tracer::create(scene);
  ASSERT_TRUE(tracer);
  Scene moved = scene;
  moved.camera.eye += glm::vec3(0.5f, 0.2f, 0.0f);
  moved.materials[0].color = glm::vec3(0.1f, 0.9f, 0.2f);
  ASSERT_TRUE((*tracer)->rebind(moved));
  TraceDesc desc{.width = 48, .height = 27, .spp = 2};
  auto kept = (*tracer)->trace(desc);
  auto fresh = traceScene(moved, desc);
  ASSERT_TRUE(kept && fresh);
  EXPECT_TRUE(kept->image == fresh->image);
  Scene shifted = moved;
  shifted.root.children[0].local[3] += glm::vec4(0.3f, 0.0f, 0.0f, 0.0f);
  EXPECT_FALSE((*tracer)->rebind(shifted));
}

}  // namespace
}  // namespace shadelab
