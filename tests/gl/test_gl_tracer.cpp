// The tracer on its own (no GL): regions, the stepped reference, packets, the lab's BVH held to
// Embree's, fur, gloss and shadows; and the probe's terms against the slides' formulas.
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

Scene builtinScene(const std::string& name, const std::vector<std::string>& sets = {}) {
  auto scene = test::builtinScene(name, sets, 0.5f);
  EXPECT_TRUE(scene) << scene.error().message;
  return scene ? *scene : Scene();
}

// A region (the probe's window on the page) is traced as in the whole picture, pixel for pixel,
// and nothing outside it. Catches a region's pixels drawing another pixel's random stream, or
// the region taken from the bottom left.
TEST(Tracer, ARegionIsTracedAsInTheWholePicture) {
  Scene scene = builtinScene("phong");
  scene.shadows = true;
  TraceDesc all{.width = 70, .height = 40, .spp = 4};
  TraceDesc part = all;
  part.region = {.x = 9, .y = 5, .width = 23, .height = 30};
  auto whole = traceScene(scene, all);
  auto region = traceScene(scene, part);
  ASSERT_TRUE(whole && region);
  int inside = 0, equal = 0, outside = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 70; ++x) {
      bool in = x >= 9 && x < 32 && y >= 5 && y < 35;
      const float* a = whole->linear.at(x, y);
      const float* b = region->linear.at(x, y);
      bool same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
      inside += in;
      equal += in && same;
      outside += !in && (b[0] != 0.0f || b[1] != 0.0f || b[2] != 0.0f);
    }
  EXPECT_EQ(equal, inside);
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(region->cameraRays, uint64_t(23 * 30 * 4));
  part.region.width = 80;
  EXPECT_FALSE(traceScene(scene, part));
}

// The page's live reference, a band of rows a step: after k passes it is the mean of the traces
// of sample sets 0 .. k - 1, pixel for pixel (what ProgressiveTrace shows at k spp), and a
// restart starts from nothing. Catches a band traced twice or skipped, a pass of the wrong
// sample set, a mean divided by the wrong count.
TEST(Tracer, TheSteppedReferenceIsTheMeanOfItsPasses) {
  Scene scene = builtinScene("phong");
  scene.shadows = true;
  const int w = 40, h = 37;  // three bands, the last partial
  SteppedTrace stepped;
  ASSERT_TRUE(stepped.restart(scene, {w, h}));
  int steps = 0;
  while (stepped.spp() < 3) {
    auto r = stepped.step(0.0);  // one band a step
    ASSERT_TRUE(r) << r.error().message;
    ++steps;
  }
  EXPECT_EQ(steps, 9);
  auto tracer = Tracer::create(scene);
  ASSERT_TRUE(tracer);
  std::vector<double> sum(size_t(w) * size_t(h) * 3, 0.0);
  for (int pass = 0; pass < 3; ++pass) {
    auto t = (*tracer)->trace({.width = w, .height = h, .spp = 1, .sequence = uint64_t(pass)});
    ASSERT_TRUE(t);
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += double(t->linear.pixels[i]);
  }
  Image8 want = Image8::create(w, h, 3);
  for (size_t i = 0; i < sum.size(); ++i) want.pixels[i] = linearToSrgb8(float(sum[i] / 3.0));
  EXPECT_TRUE(stepped.image() == want);
  EXPECT_GT(stepped.raysPerSecond(), 0.0);
  ASSERT_TRUE(stepped.restart(scene, {w, h}));
  EXPECT_EQ(stepped.spp(), 0);
  EXPECT_TRUE(stepped.image().empty());
}

// What the tracer drew one ray at a time before camera and shadow rays went in packets: every
// pixel's samples in turn, each path from its camera ray down (Shader::radiance).
struct RayByRay {
  ImageF linear;
  uint64_t rays = 0, shadowRays = 0;
};
RayByRay traceRayByRay(const Scene& scene, int w, int h, int spp) {
  World world;
  EXPECT_TRUE(world.build(scene));
  Shader shader(scene, world);
  glm::mat4 inverse =
      glm::inverse(scene.camera.projection(float(w) / float(h)) * scene.camera.view());
  RayByRay out{.linear = ImageF::create(w, h, 3)};
  int strata = std::max(1, int(std::sqrt(float(spp))));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Pcg32 rng(uint64_t(y) * uint64_t(w) + uint64_t(x));
      glm::vec3 sum(0.0f);
      for (int s = 0; s < spp; ++s) {
        float jx = (float(s % strata) + rng.nextFloat()) / float(strata);
        float jy = (float((s / strata) % strata) + rng.nextFloat()) / float(strata);
        glm::vec2 ndc((float(x) + jx) / float(w) * 2.0f - 1.0f,
                      1.0f - (float(y) + jy) / float(h) * 2.0f);
        Path path{rng};
        sum += shader.radiance(cameraRay(inverse, ndc), 6, true, path);
        out.rays += path.rays;
        out.shadowRays += path.shadowRays;
      }
      glm::vec3 c = sum / float(spp);
      for (int k = 0; k < 3; ++k) out.linear.at(x, y)[k] = c[k];
    }
  return out;
}

// The packets (4x4 camera rays, then their shadow rays light by light) give every pixel what
// one ray at a time gives it, value for value: with point lights whose shadow rays go in
// packets, an area light whose samples draw random numbers mid-path, a glossy mirror that
// bounces, a normal map (the shading normal decides which shadow rays are cast), fur's
// filtered shells; and casts the same rays, no more. Catches a lane mixed up with another, the
// random numbers drawn out of order, or a shadow ray cast for a light the shading does not ask
// about (the normal map's interpolated normal taken for its mapped one, diffuse's other
// lights); an odd size puts partial packets at the edges.
TEST(Tracer, PacketsTraceWhatOneRayAtATimeTraces) {
  struct Case {
    const char* scene;
    std::vector<std::string> sets;
    bool secondLight = false;  // diffuse lights with the first; the second casts no shadow ray
  };
  const std::vector<Case> cases = {
      {"phong", {"shadows=true"}},
      {"diffuse", {"shadows=true", "light0.radius=0.6", "shadow.samples=4"}},
      {"diffuse", {"shadows=true"}, true},
      {"envmap", {"shadows=true", "teapot.gloss=200"}},
      {"normalmap", {"shadows=true"}},
      {"fur", {"shadows=true"}},
      {"mirror", {"shadows=true"}}};
  for (const Case& c : cases) {
    Scene scene = builtinScene(c.scene, c.sets);
    if (c.secondLight) scene.lights.push_back({.position = {-3.0f, 6.0f, 2.0f}});
    auto packets = traceScene(scene, {.width = 37, .height = 21, .spp = 4});
    ASSERT_TRUE(packets) << c.scene << ": " << packets.error().message;
    RayByRay single = traceRayByRay(scene, 37, 21, 4);
    size_t differ = 0;
    for (size_t i = 0; i < single.linear.pixels.size(); ++i)
      differ += single.linear.pixels[i] != packets->linear.pixels[i];
    EXPECT_EQ(differ, 0u) << c.scene << ": values unlike one ray at a time's";
    EXPECT_EQ(packets->rays, single.rays) << c.scene;
    EXPECT_EQ(packets->shadowRays, single.shadowRays) << c.scene;
    EXPECT_GT(packets->shadowRays, 0u) << c.scene;
    EXPECT_EQ(packets->cameraRays, uint64_t(37 * 21 * 4)) << c.scene;
  }
}

// Our BVH (the web build's intersector, trace/bvh.h) against Embree on every scene, shadows on:
// camera rays meet the same surface at the same distance, facing the same way, with the same
// interpolated normal and uv; shadow rays from there get the same answer; and the traced
// pictures agree. Catches a flipped geometric normal (gl_FrontFacing), barycentrics taken in
// the wrong order, the fur shells' strand filter not applied, a box test that skips a node.
TEST(Tracer, TheBvhFindsWhatEmbreeFinds) {
  constexpr int w = 48, h = 27;
  for (const SceneSpec& d : builtinScenes()) {
    Scene scene = builtinScene(d.name);
    scene.shadows = true;
    World embree, bvh;
    ASSERT_TRUE(embree.build(scene, Intersector::Embree)) << d.name;
    ASSERT_TRUE(bvh.build(scene, Intersector::Bvh)) << d.name;
    glm::mat4 inverse =
        glm::inverse(scene.camera.projection(float(w) / float(h)) * scene.camera.view());
    int rays = 0, hits = 0, differ = 0, shadows = 0, shadowsDiffer = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        Ray ray = cameraRay(inverse, {(float(x) + 0.5f) / float(w) * 2.0f - 1.0f,
                                      1.0f - (float(y) + 0.5f) / float(h) * 2.0f});
        Hit a, b;
        bool fa = embree.intersect(ray, a), fb = bvh.intersect(ray, b);
        ++rays;
        if (fa != fb) {
          ++differ;
          continue;
        }
        if (!fa) continue;
        ++hits;
        bool same = a.surface == b.surface || a.surface->node == b.surface->node;
        same = same && std::abs(a.t - b.t) <= 1e-4f * a.t && a.front == b.front &&
               glm::dot(a.n, b.n) > 0.9999f && glm::length(a.uv - b.uv) < 1e-3f;
        if (!same) {
          ++differ;
          continue;
        }
        for (const Light& l : scene.lights) {
          if (!l.enabled || l.type == LightType::Directional) continue;
          glm::vec3 from = embree.offset(a, l.position - a.p);
          ++shadows;
          shadowsDiffer += embree.occluded(from, l.position) != bvh.occluded(from, l.position);
        }
      }
    // A ray that grazes an edge between two triangles may be given to either.
    EXPECT_LE(differ, rays / 100) << d.name << ": " << differ << " of " << rays << " camera rays";
    EXPECT_GT(hits, 50) << d.name;
    EXPECT_LE(shadowsDiffer, std::max(1, shadows / 100))
        << d.name << ": " << shadowsDiffer << " of " << shadows << " shadow rays";
    auto te = Tracer::create(scene, Intersector::Embree);
    auto tb = Tracer::create(scene, Intersector::Bvh);
    ASSERT_TRUE(te && tb) << d.name;
    auto pe = (*te)->trace({.width = 64, .height = 36, .spp = 4});
    auto pb = (*tb)->trace({.width = 64, .height = 36, .spp = 4});
    ASSERT_TRUE(pe && pb) << d.name;
    auto f = computeFlip(pe->image, pb->image);
    ASSERT_TRUE(f);
    EXPECT_LT(f->mean, 0.01f) << d.name << ": the BVH's picture unlike Embree's";
    EXPECT_EQ(pe->cameraRays, pb->cameraRays);
  }
}

// Fur is traced as the shells' geometry: each shell passes rays where no strand reaches it.
// Catches the tracer ignoring the fur's shells.
TEST(Tracer, FurShellsWidenTheSilhouette) {
  const std::vector<std::string> plain = {"floor.show=false", "sky.intensity=0", "fur.length=1.5"};
  auto covered = [&](std::vector<std::string> sets) {
    auto t = traceScene(builtinScene("fur", sets), {.width = 96, .height = 54, .spp = 4});
    EXPECT_TRUE(t);
    int n = 0;
    for (size_t i = 0; i < t->image.pixels.size(); i += 3)
      n += t->image.pixels[i] + t->image.pixels[i + 1] + t->image.pixels[i + 2] > 6;
    return n;
  };
  std::vector<std::string> skin = plain, sparse = plain;
  skin.push_back("fur.shells=1");
  sparse.push_back("fur.density=0");
  int furry = covered(plain), bare = covered(skin), none = covered(sparse);
  EXPECT_GT(furry, bare + 100) << "the fur reaches past the skin";
  EXPECT_LE(std::abs(none - bare), 5) << "without strands the shells let every ray through";
}

// Glossy reflection by rays around R: in a cube of six flat colors, a sharp mirror sphere shows
// nearly only the faces' colors; a glossy one blends them where faces meet.
// Catches the tracer's glossy lobe collapsing to a mirror.
TEST(Tracer, GlossyReflectionBlendsNeighbouringDirections) {
  auto mixed = [](float glossiness) {
    Scene s;
    s.environment = createFlatCube({glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1),
                                    glm::vec3(1, 1, 0), glm::vec3(1, 0, 1), glm::vec3(0, 1, 1)});
    s.root.add({.name = "ball",
                .mesh = s.addMesh(createSphere({.slices = 96, .stacks = 48})),
                .material = s.addMaterial({.technique = Technique::EnvironmentMap,
                                           .color = glm::vec3(0.0f),
                                           .reflectivity = 1.0f,
                                           .glossiness = glossiness})});
    s.camera = {.eye = {0.0f, 0.0f, 3.0f}, .target = {0.0f, 0.0f, 0.0f}, .fovY = 0.8f};
    auto t = traceScene(s, {.width = 64, .height = 64, .spp = 16});
    EXPECT_TRUE(t);
    int n = 0;  // pixels whose channels are neither off nor on: a blend of faces
    for (size_t i = 0; i < t->linear.pixels.size(); ++i) {
      float v = t->linear.pixels[i];
      n += v > 0.15f && v < 0.85f;
    }
    return n;
  };
  int sharp = mixed(0.0f), glossy = mixed(20.0f);
  EXPECT_GT(glossy, 3 * sharp + 100) << sharp << " vs " << glossy;
}

// Catches the tracer's shadow rays not occluding.
TEST(Tracer, ShadowsDarkenTheFloorUnderTheTeapot) {
  Scene lit = builtinScene("diffuse"), shadowed = lit;
  shadowed.shadows = true;
  auto a = traceScene(lit, {.width = 96, .height = 54, .spp = 4});
  auto b = traceScene(shadowed, {.width = 96, .height = 54, .spp = 4});
  ASSERT_TRUE(a && b);
  long darker = 0;
  for (size_t i = 0; i < a->image.pixels.size(); ++i)
    darker += b->image.pixels[i] + 20 < a->image.pixels[i];
  EXPECT_GT(darker, 50);
  EXPECT_FALSE(traceScene(lit, {.width = 0}));
}

// The probe (trace/probe.h) against slide 27's formula on the diffuse floor: N.L with the
// world-space normal, 1/d^2 from the light's position, their product with the albedo and the
// light's exposed color; the tracer's pixel there agrees with the sum. Catches a term computed
// with the wrong vector (a model-space normal, L not normalized, d instead of d^2).
TEST(Probe, TheDiffuseFloorsTermsAreSlide27s) {
  constexpr int kW = 160, kH = 90;
  Scene scene = builtinScene("diffuse");
  auto p = probePixel(scene, kW, kH, 80, 80);
  ASSERT_TRUE(p) << p.error().message;
  ASSERT_TRUE(p->hit);
  EXPECT_EQ(p->node, "floor");
  EXPECT_EQ(p->technique, Technique::Diffuse);
  const Light& light = scene.lights[0];
  glm::vec3 d = light.position - p->position;
  float distance = glm::length(d);
  ASSERT_EQ(p->lights.size(), 1u);
  const LightTerms& t = p->lights[0];
  EXPECT_NEAR(t.distance, distance, 1e-4f);
  EXPECT_NEAR(t.attenuation, 1.0f / (distance * distance), 1e-6f);
  EXPECT_NEAR(t.nDotL, glm::dot(glm::vec3(0, 1, 0), d / distance), 1e-5f);
  EXPECT_NEAR(glm::dot(p->normal, glm::vec3(0, 1, 0)), 1.0f, 1e-5f);
  glm::vec3 expected = p->albedo * t.nDotL * light.color * scene.exposure / (distance * distance);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(t.diffuse[c], expected[c], 1e-5f);
    EXPECT_NEAR(p->direct[c], expected[c], 1e-5f);
  }
  auto traced = traceScene(scene, {.width = kW, .height = kH, .spp = 16});
  ASSERT_TRUE(traced);
  const float* px = &traced->linear.pixels[(size_t(80) * kW + 80) * 3];
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(px[c], p->direct[c], 0.05f * p->direct[c] + 1e-4f);
}

// At the brightest pixel of the Phong scene, a highlight: the mirror direction of the light
// points at the eye, and the specular term is slide 34's. Catches the highlight about the wrong
// vector (L instead of R, the half vector in Phong) or the exponent left out.
TEST(Probe, APhongHighlightFollowsTheMirrorDirection) {
  constexpr int kW = 160, kH = 90;
  Scene scene = builtinScene("phong");
  auto traced = traceScene(scene, {.width = kW, .height = kH, .spp = 1});
  ASSERT_TRUE(traced);
  int best = 0;
  for (int i = 0; i < kW * kH; ++i) {
    const float* a = &traced->linear.pixels[size_t(i) * 3];
    const float* b = &traced->linear.pixels[size_t(best) * 3];
    if (a[0] + a[1] + a[2] > b[0] + b[1] + b[2]) best = i;
  }
  auto p = probePixel(scene, kW, kH, best % kW, best / kW);
  ASSERT_TRUE(p) << p.error().message;
  ASSERT_TRUE(p->hit);
  ASSERT_EQ(p->technique, Technique::Phong);
  const Material& m = scene.materials[size_t(p->material)];
  const LightTerms* top = nullptr;
  for (const LightTerms& t : p->lights)
    if (!top || t.specular.x + t.specular.y > top->specular.x + top->specular.y) top = &t;
  ASSERT_TRUE(top && top->specular.x + top->specular.y > 0.0f);
  glm::vec3 r = glm::reflect(-top->L, p->normal);
  EXPECT_GT(glm::dot(r, p->view), 0.93f) << "the highlight is where R meets the eye";
  const Light& light = scene.lights[size_t(top->light)];
  float spec = std::pow(glm::dot(top->L, glm::reflect(-p->view, p->normal)), m.shininess);
  glm::vec3 expected =
      m.specular * spec * light.specular * scene.exposure * top->attenuation * top->cone;
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(top->specular[c], expected[c], 1e-4f + 1e-4f * expected[c]);
}

}  // namespace
}  // namespace shadelab
