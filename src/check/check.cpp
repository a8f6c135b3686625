// The properties of `check` (check/check.h): a scene each, the shader's picture of it against
// the tracer's, and what a failure means.
#include "check/check.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <variant>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>

#include "base/color.h"
#include "base/file.h"
#include "base/image_io.h"
#include "base/shader_params.h"
#include "gpu/query.h"
#include "raster/renderer.h"
#include "scene/mesh.h"
#include "scene/recipes.h"
#include "scene/shapes.h"
#include "scene/surface_maps.h"
#include "scene/transform.h"
#include "trace/tracer.h"
#include "trace/world.h"

namespace shadelab {

bool CheckReport::passed() const {
  return std::none_of(properties.begin(), properties.end(),
                      [](const PropertyResult& p) { return p.status != PropertyStatus::Passed; });
}

namespace {

constexpr const char* kSubject = "subject";  // the node (or nodes) a property judges

bool lit(Technique t) {
  return t == Technique::Diffuse || t == Technique::Phong || t == Technique::BlinnPhong ||
         t == Technique::NormalMap || t == Technique::EnvironmentMap || t == Technique::Fur;
}
bool specular(Technique t) {
  return t == Technique::Phong || t == Technique::BlinnPhong || t == Technique::NormalMap ||
         t == Technique::EnvironmentMap || t == Technique::Fur;
}

// What a property's scene is made from: the checked technique, and its shader's files.
struct Maker {
  Technique technique;
  const CheckedShader& shader;
  std::map<std::string, UniformValue> uniforms;  // its annotated Params, at their defaults

  Material material(glm::vec3 color = {0.8f, 0.55f, 0.35f}) const {
    Material m{.technique = technique, .color = color};
    if (specular(technique)) m.specular = {0.5f, 0.4f, 0.3f};
    m.shininess = 24.0f;
    m.fragmentShader = shader.fragment;
    m.vertexShader = shader.fragment.empty() ? "" : shader.vertex;
    m.uniforms = uniforms;
    // Fur's lighting is judged on its skin alone, at full brightness; its own properties add
    // shells, strands, root shade, gravity and lag.
    if (technique == Technique::Fur) m.fur = Fur{.shells = 1, .rootShade = 1.0f};
    return m;
  }
};

Scene emptyScene(glm::vec3 eye, glm::vec3 target, float fov) {
  Scene s;
  s.camera = Camera{.eye = eye, .target = target, .fovY = fov};
  s.background = glm::vec3(0.0f);
  return s;
}

// Slide 27's light, (10, 10, 8), in every scene: a shader that writes the lecture's constant in
// place of the light's color still meets the reference. Distances keep the pictures unclipped.
constexpr glm::vec3 kLectureLight{10.0f, 10.0f, 8.0f};

Light pointLight(glm::vec3 position) {
  return Light{.position = position, .color = kLectureLight, .specular = kLectureLight};
}

void addNode(Scene& s, const std::string& name, Mesh mesh, Material m, glm::mat4 local) {
  int mesh_ = s.addMesh(std::move(mesh));
  int material = s.addMaterial(std::move(m));
  s.root.add(Node{.name = name, .local = local, .mesh = mesh_, .material = material});
}

Mesh floorMesh() {
  return createPlane({.halfSize = 3.0f, .uvRepeat = 1.0f, .subdivisions = 6});
}

// The floor of slide 27: a plane under a point light, seen from above at a slant.
Scene floorScene(Material m, glm::vec3 offset = glm::vec3(0.0f)) {
  Scene s = emptyScene(offset + glm::vec3(0, 5, 4.5f), offset, 1.0f);
  addNode(s, kSubject, floorMesh(), std::move(m), translate(offset));
  s.lights.push_back(pointLight(offset + glm::vec3(1.2f, 2.95f, 0.6f)));
  return s;
}

Scene sphereScene(const Maker& k, Material m, glm::mat4 local, glm::vec3 light,
                  glm::vec3 eye = {0, 0.4f, 3.2f}) {
  Scene s = emptyScene(eye, {0, 0, 0}, 0.9f);
  addNode(s, kSubject, createSphere({.radius = 1.0f, .slices = 64, .stacks = 32}), std::move(m),
          local);
  s.lights.push_back(pointLight(light));
  if (specular(k.technique)) s.ambient = {0.04f, 0.05f, 0.07f};
  return s;
}

// A plain floor without its specular term: irradiance alone.
Material matte(const Maker& k) {
  Material m = k.material();
  m.specular = glm::vec3(0.0f);
  return m;
}

// A tangent-space normal map: gentle bumps (smooth noise, magnified on screen so that both
// renderers filter it alike) on a constant lean of `tilt` (x, y), which every mistake in the
// frame turns the wrong way; green-down: stored as DirectX writes it.
Texture bumpMap(int channels, bool greenDown = false, glm::vec2 tilt = {0.45f, -0.3f}) {
  Image8 bumps = heightToNormalMap(createNoiseHeight({.size = 32, .cells = 4, .seed = 5}), 2.0f, 3);
  Image8 image = Image8::create(bumps.width, bumps.height, channels, 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* b = bumps.at(x, y);
      glm::vec3 n = glm::vec3(b[0], b[1], b[2]) / 127.5f - 1.0f;
      n = glm::normalize(glm::vec3(glm::vec2(n) * 0.3f + tilt, n.z));
      if (greenDown) n.y = -n.y;
      for (int c = 0; c < channels; ++c)
        image.at(x, y)[c] = uint8_t(std::lround((n[c] + 1.0f) * 127.5f));
    }
  return Texture{
      .name = "check:bumps", .image = std::move(image), .srgb = false, .anisotropy = 1.0f};
}

// The matte floor under a light of another type, pointing along `direction`.
Scene floorLitBy(const Maker& k, LightType type, glm::vec3 direction) {
  Scene s = floorScene(matte(k));
  s.lights[0].type = type;
  s.lights[0].direction = direction;
  return s;
}

// A normal-mapped plane at `local`, under a light close enough to rake the bumps.
Scene bumpScene(const Maker& k, Texture map, glm::mat4 local, Mesh mesh,
                std::function<void(Material&)> tweak = {}) {
  Scene s = emptyScene({0.0f, 3.2f, 2.6f}, {0, 0, 0}, 0.9f);
  Material m = matte(k);
  m.normalMap = s.addTexture(std::move(map));
  if (tweak) tweak(m);
  addNode(s, kSubject, std::move(mesh), std::move(m), local);
  s.lights.push_back(pointLight({-2.7f, 2.0f, 1.35f}));
  return s;
}

Mesh bumpPlane() {
  return createPlane({.halfSize = 1.5f, .uvRepeat = 0.4f, .subdivisions = 4});
}

// The sky a reflection or a refraction looks up.
Scene skyScene(glm::vec3 eye) {
  Scene s = emptyScene(eye, {0, 0, 0}, 0.9f);
  s.environment = createSky({.size = 32, .sunColor = glm::vec3(0.0f)});
  s.lights.push_back(pointLight({-4.5f, 5.6f, 6.7f}));
  return s;
}

// Every material's color moved into a texture of that one color, the material's own left
// white: the lab's shaders multiply the two, the lecture's (slide 27) and LearnOpenGL's read
// the texture alone, and all of them then see the same albedo.
Scene albedoInTextures(Scene s) {
  for (Material& m : s.materials) {
    if (m.texture >= 0 || m.color == glm::vec3(1.0f)) continue;
    Image8 image = Image8::create(4, 4, 3);
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        for (int c = 0; c < 3; ++c) image.at(x, y)[c] = uint8_t(linearToSrgb8(m.color[c]));
    m.texture = s.addTexture(Texture{.name = "check:albedo", .image = std::move(image)});
    // What the texture holds: the color as 8 bits carry it.
    m.color = glm::vec3(1.0f);
  }
  return s;
}

// A dark plane at `local` under the sky, its material as `tweak` makes it (a mirror, glass).
Scene skyPlane(const Maker& k, glm::vec3 eye, float halfSize, glm::mat4 local,
               const std::function<void(Material&)>& tweak) {
  Scene s = skyScene(eye);
  Material m = k.material({0.1f, 0.1f, 0.1f});
  tweak(m);
  addNode(s, kSubject, createPlane({.halfSize = halfSize, .subdivisions = 4}), m, local);
  return s;
}

// A strand texture of `lengths` (a square of cells, row by row), one texel a cell, magnified,
// read as the nearest texel by both renderers. Each length sits 0.105 above a shell's height
// (and 0.02 below the next's at 8 shells), so that every fragment drawn is opaque (fur.frag's
// soft tips fade over 1/12) and the picture is the tracer's, which draws shells opaque.
Texture strandTexture(const std::vector<float>& lengths) {
  int n = int(std::lround(std::sqrt(float(lengths.size()))));
  Image8 image = Image8::create(n, n, 1);
  for (int i = 0; i < n * n; ++i)
    image.pixels[size_t(i)] = uint8_t(std::lround(lengths[size_t(i)] * 255.0f));
  return Texture{.name = "check:strands",
                 .image = std::move(image),
                 .srgb = false,
                 .anisotropy = 1.0f,
                 .nearest = true};
}

// A furred sphere: shells of `length` (model units) under a uniform scale, every strand as
// long as the fur, `tweak` for gravity or lag.
Scene furSphere(const Maker& k, const std::function<void(Scene&, Material&)>& tweak = {}) {
  Scene s = emptyScene({0.0f, 0.5f, 3.4f}, {0, 0, 0}, 0.9f);
  Material m = matte(k);
  m.fur = Fur{.shells = 8,
              .length = 0.4f,
              .strands = s.addTexture(strandTexture({1.0f})),
              .strandScale = 1.0f,
              .rootShade = 0.45f};
  if (tweak) tweak(s, m);
  addNode(s, kSubject, createSphere({.radius = 1.0f, .slices = 64, .stacks = 32}), std::move(m),
          scale(glm::vec3(0.8f)));
  s.lights.push_back(pointLight({-1.6f, 2.4f, 2.9f}));
  return s;
}

// One property: its scene, and what its failure means. `diagnose` may name the mistake more
// exactly from the pictures (the falloff's exponent); `after`: what must pass first.
struct Frame;
struct Property {
  const char* name;
  const char* statement;
  const char* mistake;
  std::function<bool(Technique)> applies;
  std::function<Scene(const Maker&)> scene;
  std::vector<const char*> after = {};
  std::function<std::string(const Frame&, const Scene&)> diagnose = {};
  bool lecture = true;  // false: what the lab's techniques have beyond the lecture's slides
};

// What both renderers made of a property's scene.
struct Frame {
  int size = 0;
  Image8 raster, traced;
  std::vector<uint8_t> judged;     // 1: the subject, away from its outline
  std::vector<glm::vec3> points;   // the world point each pixel's centre sees
  std::vector<glm::vec3> normals;  // ... and its interpolated normal, facing the eye
};

glm::vec3 linearAt(const Image8& image, int x, int y) {
  const uint8_t* p = image.at(x, y);
  return {srgb8ToLinear(p[0]), srgb8ToLinear(p[1]), srgb8ToLinear(p[2])};
}

int codeDifference(const Frame& f, int x, int y) {
  const uint8_t *a = f.raster.at(x, y), *b = f.traced.at(x, y);
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

// The subject's pixels whose 3x3 neighbourhood is all the subject: an outline pixel's one
// sample may fall on either side in either renderer.
Result<void> findSubject(const Scene& scene, Frame& f) {
  World world;
  if (auto r = world.build(scene); !r) return r.error();
  const int n = f.size;
  glm::mat4 inverse = glm::inverse(scene.camera.projection(1.0f) * scene.camera.view());
  std::vector<uint8_t> on(size_t(n * n), 0);
  f.points.assign(size_t(n * n), glm::vec3(0.0f));
  f.normals.assign(size_t(n * n), glm::vec3(0.0f));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      Ray ray = cameraRay(inverse, {(float(x) + 0.5f) / float(n) * 2.0f - 1.0f,
                                    1.0f - (float(y) + 0.5f) / float(n) * 2.0f});
      Hit h;
      if (!world.intersect(ray, h) || h.surface->node != kSubject) continue;
      size_t i = size_t(y * n + x);
      on[i] = 1;
      f.points[i] = h.p;
      f.normals[i] = h.n;
    }
  f.judged.assign(size_t(n * n), 0);
  for (int y = 1; y + 1 < n; ++y)
    for (int x = 1; x + 1 < n; ++x) {
      bool all = true;
      for (int dy = -1; dy <= 1 && all; ++dy)
        for (int dx = -1; dx <= 1 && all; ++dx) all = on[size_t((y + dy) * n + x + dx)] != 0;
      f.judged[size_t(y * n + x)] = all;
    }
  return {};
}

std::string vec(glm::vec3 v) {
  return fmt::format("({:.2f}, {:.2f}, {:.2f})", v.x, v.y, v.z);
}

// Where the shader is furthest off: the point, the pixel, both values.
std::string worst(const Frame& f) {
  int best = -1, bx = 0, by = 0;
  for (int y = 0; y < f.size; ++y)
    for (int x = 0; x < f.size; ++x) {
      if (!f.judged[size_t(y * f.size + x)]) continue;
      int d = codeDifference(f, x, y);
      if (d > best) best = d, bx = x, by = y;
    }
  if (best < 0) return "";
  const uint8_t *a = f.raster.at(bx, by), *b = f.traced.at(bx, by);
  return fmt::format(
      "worst at {} (normal {}), pixel {},{} of {}x{}: the shader gives sRGB ({}, {}, {}), the "
      "reference ({}, {}, {})",
      vec(f.points[size_t(by * f.size + bx)]), vec(f.normals[size_t(by * f.size + bx)]), bx, by,
      f.size, f.size, a[0], a[1], a[2], b[0], b[1], b[2]);
}

// Least squares slope of y on x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double n = double(x.size()), sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  }
  double d = n * sxx - sx * sx;
  return std::abs(d) < 1e-12 ? 0.0 : (n * sxy - sx * sy) / d;
}

// The floor's mistake, from how the shader's irradiance over the tracer's varies with the
// distance to the light and the angle to it (log-log slopes), and per channel.
std::string diagnoseFalloff(const Frame& f, const Scene& scene) {
  glm::vec3 light = scene.lights[0].position;
  std::vector<double> logD, logCos, logRatio;
  int dark = 0, bright = 0;
  glm::dvec3 channelSum(0.0);
  for (int y = 0; y < f.size; ++y)
    for (int x = 0; x < f.size; ++x) {
      size_t i = size_t(y * f.size + x);
      if (!f.judged[i]) continue;
      glm::vec3 got = linearAt(f.raster, x, y), want = linearAt(f.traced, x, y);
      float g = got.x + got.y + got.z, w = want.x + want.y + want.z;
      if (w < 0.02f) continue;
      ++bright;
      if (g < 0.1f * w) ++dark;
      // Away from clipping and the bottom codes, where a ratio means something.
      if (g < 0.01f || std::max({got.x, got.y, got.z}) > 0.95f) continue;
      glm::vec3 L = light - f.points[i];
      float d = glm::length(L), c = glm::dot(f.normals[i], L) / d;
      if (c < 0.05f) continue;
      logD.push_back(std::log(d));
      logCos.push_back(std::log(c));
      logRatio.push_back(std::log(double(g) / double(w)));
      channelSum += glm::dvec3(got) / glm::dvec3(glm::max(want, glm::vec3(1e-4f)));
    }
  if (bright > 0 && dark * 2 > bright)
    return "the floor under the light is dark: L points from the light to the surface "
           "(P - lightPos), N.L is negated, or nothing is lit at all (an unfed uniform?)";
  if (logD.size() < 8) return "";
  double k = 2.0 - slope(logD, logRatio);
  if (std::abs(k) < 0.35)
    return "irradiance does not fall with distance: the attenuation is a constant (is it "
           "`L.length()`? In GLSL that is the component count, 3; the distance is length(L))";
  if (std::abs(k - 1.0) < 0.35)
    return "irradiance falls as 1/d, not 1/d^2 (the distance divides once, or L is left "
           "unnormalized so that N.L grows with d)";
  if (std::abs(k - 2.0) > 0.35) return fmt::format("irradiance falls as 1/d^{:.1f}, not 1/d^2", k);
  double cosine = 1.0 - slope(logCos, logRatio);
  if (cosine < 0.6) return "the angle to the light is ignored: irradiance lacks the N.L factor";
  glm::dvec3 mean = channelSum / double(logD.size());
  double lo = std::min({mean.x, mean.y, mean.z}), hi = std::max({mean.x, mean.y, mean.z});
  if (hi > 1.08 * lo)
    return fmt::format(
        "the channels are off by different factors (red {:.2f}, green {:.2f}, blue {:.2f} of "
        "the reference): a color is applied to one channel",
        mean.x, mean.y, mean.z);
  return "";
}

std::vector<Property> properties() {
  auto isLit = [](Technique t) { return lit(t); };
  auto isSpecular = [](Technique t) { return specular(t); };
  auto is = [](Technique want) { return [want](Technique t) { return t == want; }; };
  std::vector<Property> list;
  list.push_back({"falloff",
                  "irradiance falls as 1/d^2 and with N.L (slide 27)",
                  "the floor's irradiance is not I max(N.L, 0) / d^2",
                  isLit,
                  [](const Maker& k) { return floorScene(matte(k)); },
                  {},
                  diagnoseFalloff});
  list.push_back({"world-position",
                  "a moved object is lit where it stands",
                  "the position is not carried into world space: a moved object is lit as if it "
                  "stood at the origin",
                  isLit,
                  [](const Maker& k) {
                    return floorScene(matte(k), {2.5f, 0.0f, -1.5f});
                  },
                  {"falloff"}});
  list.push_back(
      {"world-normal",
       "a rotated object is lit by its rotated normal",
       "the normal is not carried into world space: a rotated object is lit as if unrotated",
       isLit,
       [](const Maker& k) {
         Scene s = emptyScene({0.3f, 1.0f, 5.0f}, {0, 0, 0}, 0.9f);
         addNode(s, kSubject, createPlane({.halfSize = 1.6f, .subdivisions = 4}), matte(k),
                 rotate(0.45f, {0, 1, 0}) * rotate(1.2f, {1, 0, 0}));
         s.lights.push_back(pointLight({-1.1f, 2.55f, 3.65f}));
         return s;
       },
       {"world-position"}});
  list.push_back(
      {"unit-normal",
       "the shading normal is unit length after interpolation and scaling",
       "the normal is not renormalized: its length (not 1 after a scale or interpolation) "
       "scales the light",
       isLit,
       [](const Maker& k) {
         return sphereScene(k, matte(k), scale(glm::vec3(0.55f)), {2.1f, 2.1f, 2.8f});
       },
       {"falloff"}});
  list.push_back(
      {"normal-matrix",
       "under a non-uniform scale the normal stays perpendicular to the surface",
       "the normal is transformed by the model matrix, not by its inverse transpose: under a "
       "non-uniform scale it leans off the surface",
       isLit,
       [](const Maker& k) {
         return sphereScene(k, matte(k),
                            rotate(0.6f, {0, 0, 1}) * scale(glm::vec3(1.3f, 0.45f, 0.9f)),
                            {1.7f, 2.55f, 2.8f});
       },
       {"unit-normal", "world-normal"}});
  list.push_back({"back-faces",
                  "a back face is lit from its own side",
                  "back faces are lit from the wrong side: the normal is not turned toward the "
                  "viewer where gl_FrontFacing is false",
                  isLit,
                  [](const Maker& k) {
                    Scene s = emptyScene({0.2f, -4.0f, 3.0f}, {0, 0, 0}, 0.9f);
                    addNode(s, kSubject, floorMesh(), matte(k), glm::mat4(1.0f));
                    s.lights.push_back(pointLight({0.8f, -3.1f, 0.6f}));
                    return s;
                  },
                  {"falloff"}});
  list.push_back({"dark-side",
                  "the side facing away from the light stays dark",
                  "the side facing away from the light is lit: N.L is not clamped at 0 (abs(), "
                  "or a term added where N.L <= 0)",
                  isLit,
                  [](const Maker& k) {
                    Material m = k.material();
                    return sphereScene(k, m, glm::mat4(1.0f), {3.7f, 0.85f, -2.3f});
                  },
                  {"falloff"}});
  list.push_back(
      {"colors",
       "each color multiplies all three channels",
       "a color does not reach all three channels: the albedo (material color times "
       "texture), the light's, the ambient or the specular color dropped or reduced to one "
       "component",
       isLit,
       [](const Maker& k) {
         Material m = k.material({0.35f, 0.6f, 0.9f});
         if (specular(k.technique)) m.specular = {0.7f, 0.45f, 0.25f};
         m.shininess = 6.0f;  // a wide highlight: its color shows over many pixels
         Scene s = sphereScene(k, m, glm::mat4(1.0f), {-2.1f, 2.55f, 3.1f});
         if (specular(k.technique)) s.ambient = {0.25f, 0.1f, 0.04f};
         return s;
       },
       {"falloff"}});
  list.push_back(
      {"highlight",
       "the highlight follows the mirror direction toward the eye",
       "the highlight is not where the light's mirror direction meets the eye: "
       "R = reflect(-L, N) (Blinn: H = normalize(L + V)), with V the unit vector "
       "from the point to the camera (cameraPos - P, not -P)",
       isSpecular,
       [](const Maker& k) {
         Material m = k.material({0.3f, 0.3f, 0.35f});
         m.specular = glm::vec3(0.6f);
         m.shininess = 30.0f;
         return sphereScene(k, m, glm::mat4(1.0f), {-2.8f, 3.5f, 4.2f}, {1.4f, 0.9f, 3.0f});
       },
       {"falloff"}});
  list.push_back({"spot",
                  "a spot's cone fades smoothly about its axis",
                  "the spot's cone is missing or wrong: it is smoothstep(cos outer, cos inner, "
                  "cos theta), theta the angle between the axis and the direction from the light",
                  isLit,
                  [](const Maker& k) {
                    Scene s = floorLitBy(k, LightType::Spot, {0.35f, -1.0f, 0.15f});
                    s.lights[0].position = {0.3f, 3.1f, 0.0f};
                    s.lights[0].angle = 0.55f;
                    s.lights[0].softness = 0.6f;
                    return s;
                  },
                  {"falloff"},
                  {},
                  false});
  list.push_back({"directional",
                  "a directional light shines along its direction",
                  "a directional light is not lit along its direction: L = -direction (toward the "
                  "light), with no falloff",
                  isLit,
                  [](const Maker& k) {
                    Scene s = floorLitBy(k, LightType::Directional, {0.4f, -1.0f, -0.3f});
                    s.lights[0].color = s.lights[0].specular = {0.55f, 0.45f, 0.35f};  // no 1/d^2
                    return s;
                  },
                  {"falloff"},
                  {},
                  false});
  list.push_back(
      {"shadow",
       "a shadow falls where the light is blocked, and only there",
       "the shadow is in the wrong place: the shadow map is looked up with a point not in "
       "world space, the wrong cube face, or a bias toward the wrong side",
       isLit,
       [](const Maker& k) {
         Scene s = floorScene(matte(k));
         Material blocker = matte(k);
         s.addMaterial(blocker);
         int mesh = s.addMesh(createSphere({.radius = 0.45f}));
         s.root.add(Node{.name = "blocker",
                         .local = translate({0.2f, 0.8f, 0.9f}),
                         .mesh = mesh,
                         .material = int(s.materials.size()) - 1});
         s.shadows = true;
         return s;
       },
       {"falloff"},
       {},
       false});
  // The normal map's own (slides 43-50).
  auto normalMap = is(Technique::NormalMap);
  list.push_back(
      {"map-decode",
       "the map's texels decode to tangent-space directions",
       "the map's texels are not decoded into directions: n = texel * 2 - 1 (bytes: "
       "x / 127.5 - 1), z out of the surface",
       normalMap,
       [](const Maker& k) { return bumpScene(k, bumpMap(3), glm::mat4(1.0f), bumpPlane()); },
       {"falloff"}});
  list.push_back(
      {"two-channel",
       "a two-channel map's z is rebuilt (slide 48)",
       "a two-channel map's z is not rebuilt as sqrt(1 - x^2 - y^2)",
       normalMap,
       [](const Maker& k) {
         return bumpScene(k, bumpMap(2, false, {0.6f, -0.45f}), glm::mat4(1.0f), bumpPlane());
       },
       {"map-decode"}});
  list.push_back({"map-rotated",
                  "a rotated object's bumps turn with it",
                  "the tangent frame is not carried into world space: a rotated object's bumps "
                  "are lit as if it were unrotated",
                  normalMap,
                  [](const Maker& k) {
                    return bumpScene(k, bumpMap(3),
                                     rotate(2.2f, {0, 1, 0}) * rotate(-0.4f, {1, 0, 0}),
                                     bumpPlane());
                  },
                  {"map-decode"}});
  list.push_back({"uv-mirrored",
                  "where the UVs are mirrored, the bumps are not inside out",
                  "tangent handedness is ignored: where the UVs are mirrored (tangent w = -1) the "
                  "bitangent must be w * cross(N, T)",
                  normalMap,
                  [](const Maker& k) {
                    Mesh mesh = bumpPlane();
                    for (glm::vec2& uv : mesh.uvs) uv.x = 1.0f - uv.x;
                    computeTangents(mesh);
                    return bumpScene(k, bumpMap(3), glm::mat4(1.0f), std::move(mesh));
                  },
                  {"map-decode"}});
  list.push_back({"mirrored-object",
                  "a mirrored object's bumps are not inside out",
                  "a mirrored object (negative scale) keeps its tangent's handedness: it must "
                  "flip where the model matrix's determinant is negative",
                  normalMap,
                  [](const Maker& k) {
                    return bumpScene(k, bumpMap(3), scale({-1.0f, 1.0f, 1.0f}), bumpPlane());
                  },
                  {"map-decode"}});
  list.push_back({"map-back-face",
                  "a back face's mapped normal faces the viewer",
                  "a back face is lit by its front's mapped normal: it must be turned toward the "
                  "viewer where gl_FrontFacing is false",
                  normalMap,
                  [](const Maker& k) {
                    Scene s = bumpScene(k, bumpMap(3), glm::mat4(1.0f), bumpPlane());
                    s.camera.eye = {0.0f, -3.2f, 2.6f};
                    s.lights[0].position = {-2.7f, -2.0f, 1.35f};
                    return s;
                  },
                  {"map-decode"}});
  list.push_back({"green-down",
                  "a DirectX (green-down) map lights as its OpenGL twin",
                  "a DirectX (green-down) map's y is not flipped",
                  normalMap,
                  [](const Maker& k) {
                    return bumpScene(k, bumpMap(3, true), glm::mat4(1.0f), bumpPlane(),
                                     [](Material& m) { m.normalGreenDown = true; });
                  },
                  {"map-decode"}});
  list.push_back({"strength",
                  "normalStrength scales the bumps' slope",
                  "normalStrength does not scale the map's x and y alike (and only them)",
                  normalMap,
                  [](const Maker& k) {
                    return bumpScene(k, bumpMap(3), glm::mat4(1.0f), bumpPlane(),
                                     [](Material& m) { m.normalStrength = 0.4f; });
                  },
                  {"map-decode"}});
  list.push_back({"skewed-tangents",
                  "a tangent not perpendicular to the normal is made so",
                  "the tangent is not made perpendicular to the normal (Gram-Schmidt: T - N "
                  "dot(N, T)) before the frame is built",
                  normalMap,
                  [](const Maker& k) {
                    Mesh mesh = bumpPlane();
                    for (size_t i = 0; i < mesh.tangents.size(); ++i) {
                      glm::vec3 t =
                          glm::normalize(glm::vec3(mesh.tangents[i]) + 0.7f * mesh.normals[i]);
                      mesh.tangents[i] = glm::vec4(t, mesh.tangents[i].w);
                    }
                    return bumpScene(k, bumpMap(3), glm::mat4(1.0f), std::move(mesh));
                  },
                  {"map-decode"}});
  // Environment mapping's own (slides 38-42).
  auto envmap = is(Technique::EnvironmentMap);
  list.push_back({"reflection",
                  "the sky is reflected about the normal",
                  "the sky is not reflected about the normal: R = reflect(-V, N), V the unit "
                  "vector toward the eye",
                  envmap,
                  [](const Maker& k) {
                    return skyPlane(k, {0.6f, 0.8f, 3.2f}, 1.4f,
                                    rotate(-0.6f, {0, 1, 0}) * rotate(0.9f, {1, 0, 0}),
                                    [](Material& m) { m.reflectivity = 0.85f; });
                  },
                  {"falloff"}});
  list.push_back({"fresnel",
                  "reflectance rises toward grazing angles (Schlick)",
                  "Schlick's Fresnel does not rise toward grazing angles: F = F0 + (1 - F0) "
                  "(1 - cos theta)^5",
                  envmap,
                  [](const Maker& k) {  // the floor, grazing at its far edge
                    return skyPlane(k, {0.3f, 1.1f, 3.0f}, 2.0f, glm::mat4(1.0f), [](Material& m) {
                      m.reflectivity = 0.04f;
                      m.fresnel = true;
                    });
                  },
                  {"reflection"}});
  list.push_back({"refraction",
                  "light entering glass bends by Snell's law",
                  "the refraction does not bend by Snell's law entering the glass: T = "
                  "refract(-V, N, 1 / ior)",
                  envmap,
                  [](const Maker& k) {
                    return skyPlane(k, {0.0f, 0.6f, 3.4f}, 1.4f,
                                    rotate(0.5f, {0, 1, 0}) * rotate(1.1f, {1, 0, 0}),
                                    [](Material& m) {
                                      m.transmission = 1.0f;
                                      m.ior = 1.5f;
                                    });
                  },
                  {"falloff"}});
  // Shell fur's own (slides 54-60).
  auto fur = is(Technique::Fur);
  list.push_back({"root-shade",
                  "the skin is shaded darker by rootShade (shell 0: h = 0)",
                  "the skin is not darkened by rootShade: the albedo is mix(rootShade, 1, h), h "
                  "= shell / shellCount, 0 at the skin",
                  fur,
                  [](const Maker& k) {
                    Material m = matte(k);
                    m.fur.rootShade = 0.45f;
                    return floorScene(m);
                  },
                  {"falloff"}});
  list.push_back(
      {"shells",
       "shell i stands i / shells of the fur's length out along the normal",
       "the shells do not stand out along the normal by h * length (model units, before the "
       "model matrix), or are shaded with another h than shell / shellCount",
       fur,
       [](const Maker& k) { return furSphere(k); },
       {"falloff"}});
  list.push_back({"strands",
                  "a shell shows only where a strand reaches above its height",
                  "the strands do not end at their length: shell i must be discarded where the "
                  "strand texture (at uv * strandScale) is at most h = i / shells",
                  fur,
                  [](const Maker& k) {
                    Scene s = emptyScene({0.0f, 3.0f, 2.6f}, {0, 0, 0}, 0.8f);
                    Material m = matte(k);
                    m.fur = Fur{
                        .shells = 8,
                        .length = 0.5f,
                        .strands = s.addTexture(strandTexture(
                            {0.355f, 0.855f, 0.605f, 0.23f, 0.98f, 0.355f, 0.73f, 0.48f, 0.605f})),
                        .strandScale = 2.0f,
                        .rootShade = 0.3f};  // each shell its own brightness
                    addNode(s, kSubject, createPlane({.halfSize = 1.5f, .subdivisions = 4}),
                            std::move(m), glm::mat4(1.0f));
                    s.lights.push_back(pointLight({0.8f, 2.6f, 1.4f}));
                    return s;
                  },
                  {"shells"}});
  list.push_back(
      {"gravity",
       "gravity bends the tips by g h^2 (slide 60), the roots not at all",
       "gravity does not bend the shells by gravity * h^2 in world space (linear in h, "
       "in model space, or not at all)",
       fur,
       [](const Maker& k) {
         return furSphere(k, [](Scene&, Material& m) { m.fur.gravity = {0.3f, -0.25f, 0.0f}; });
       },
       {"shells"}});
  list.push_back(
      {"lag",
       "shell i takes the pose of i / lagShells steps ago (slide 59)",
       "the shells do not lag: shell i must be placed by the past model matrix i / lagShells "
       "steps back (prevMat), not by the current one",
       fur,
       [](const Maker& k) {
         return furSphere(k, [](Scene& s, Material& m) {
           m.fur.lagShells = 2;
           std::vector<glm::mat4>& past = s.pastWorlds[kSubject];
           for (int i = 0; i < kFurHistory; ++i)  // newest first: the node moved right
             past.push_back(translate({-0.06f * float(i), 0.0f, 0.0f}) * scale(glm::vec3(0.8f)));
         });
       },
       {"shells"}});
  return list;
}

}  // namespace

Result<uint64_t> loopedPixels(Scene scene, glm::ivec2 size, const std::string& shaderDir) {
  scene.shadows = false;
  scene.environment = Environment{};
  auto renderer = Renderer::create({.shaderDir = shaderDir,
                                    .width = size.x,
                                    .height = size.y,
                                    .msaa = 1,
                                    .loopGuard = kLoopLimit});
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(scene); !r) return r.error();
#ifdef __EMSCRIPTEN__
  // ES counts no samples, only whether any passed: 1 for any (endlessLoop says no number).
  Query samples = Query::create(GL_ANY_SAMPLES_PASSED);
#else
  Query samples = Query::create(GL_SAMPLES_PASSED);
#endif
  samples.begin();
  renderer->render(scene);
  samples.end();
  return samples.result();
}

std::string endlessLoop(uint64_t pixels) {
  return fmt::format(
      "an endless loop: {} ran more than {} loop iterations in one invocation (llvmpipe ends such "
      "a loop at its cap; a GPU hangs or resets)",
      kGlEs ? std::string("pixels") : fmt::format("{} pixels", pixels), kLoopLimit);
}

bool checkable(Technique technique) {
  return lit(technique);
}

std::vector<std::string> checkPropertyNames(Technique technique) {
  std::vector<std::string> names;
  for (const Property& p : properties())
    if (p.applies(technique)) names.push_back(p.name);
  return names;
}

Result<CheckReport> checkShader(const CheckedShader& shader, const CheckDesc& desc) {
  if (!checkable(shader.technique))
    return makeError(
        "check --as {}: expected diffuse, phong, blinn-phong, normalmap, envmap or fur",
        techniqueName(shader.technique));
  if (desc.size < 16 || desc.size > 1024)
    return makeError("check size {}: expected 16 to 1024 pixels", desc.size);
  auto renderer = Renderer::create(
      {.shaderDir = desc.shaderDir, .width = desc.size, .height = desc.size, .msaa = 1});
  if (!renderer) return renderer.error();
  CheckReport report{.technique = shader.technique};
  Maker maker{shader.technique, shader, {}};
  if (!shader.fragment.empty()) {
    auto text = readTextFile(shader.fragment);
    if (!text) return text.error();
    auto annotated = annotatedUniforms(*text, shader.fragment);
    if (!annotated) return annotated.error();
    for (const ShaderParam& a : *annotated)
      std::visit(
          [&](const auto& v) {
            if constexpr (!std::is_same_v<std::decay_t<decltype(v)>, std::string>)
              maker.uniforms[a.param.name] = v;
          },
          a.param.defaultValue);
  }
  for (const Property& p : properties()) {
    if (!p.applies(shader.technique) || (desc.lectureOnly && !p.lecture)) continue;
    PropertyResult result{.name = p.name, .statement = p.statement};
    std::vector<std::string> unmet;
    for (const char* r : p.after)
      for (const PropertyResult& done : report.properties)
        if (done.name == r && done.status != PropertyStatus::Passed) unmet.push_back(r);
    if (!unmet.empty()) {
      result.status = PropertyStatus::NotJudged;
      result.mistake = fmt::format("not judged until {} passes", fmt::join(unmet, " and "));
      report.properties.push_back(std::move(result));
      continue;
    }
    Scene scene = albedoInTextures(p.scene(maker));
    if (report.properties.empty()) {  // before any draw without the guard (a GPU would hang)
      auto looped = loopedPixels(scene, {desc.size, desc.size}, desc.shaderDir);
      if (!looped) return looped.error();
      if (*looped > 0) {
        report.properties.push_back({.name = "loops-end",
                                     .statement = "every loop ends",
                                     .status = PropertyStatus::Failed,
                                     .mistake = endlessLoop(*looped)});
        return report;
      }
    }
    if (auto r = renderer->upload(scene); !r) return r.error();
    for (const std::string& w : renderer->warnings())
      if (std::find(report.warnings.begin(), report.warnings.end(), w) == report.warnings.end())
        report.warnings.push_back(w);
    renderer->render(scene);
    Frame f{.size = desc.size, .raster = renderer->readback()};
    auto traced = traceScene(
        scene, {.width = desc.size, .height = desc.size, .centres = true, .maxDepth = 4});
    if (!traced) return traced.error();
    f.traced = std::move(traced->image);
    if (auto r = findSubject(scene, f); !r) return r.error();
    if (!desc.imagesDir.empty()) {
      std::string base = desc.imagesDir + "/" + p.name;
      if (!savePng(f.raster, base + ".shader.png") || !savePng(f.traced, base + ".reference.png"))
        return makeError("{}: cannot write the property's pictures there", desc.imagesDir);
    }
    for (int y = 0; y < f.size; ++y)
      for (int x = 0; x < f.size; ++x) {
        if (!f.judged[size_t(y * f.size + x)]) continue;
        ++result.compared;
        result.off += codeDifference(f, x, y) > kCheckTolerance;
      }
    if (result.off > std::max(2, int(kCheckOffShare * float(result.compared)))) {
      result.status = PropertyStatus::Failed;
      std::string named = p.diagnose ? p.diagnose(f, scene) : "";
      result.mistake = named.empty() ? p.mistake : named;
      result.where = fmt::format("{} of {} pixels off; {}", result.off, result.compared, worst(f));
    }
    report.properties.push_back(std::move(result));
  }
  return report;
}

std::string checkReportJson(const CheckReport& r, const CheckedShader& shader) {
  using Json = nlohmann::ordered_json;
  Json props = Json::array();
  for (const PropertyResult& p : r.properties) {
    Json j = {{"name", p.name},
              {"holds", p.statement},
              {"status", p.status == PropertyStatus::Passed   ? "passed"
                         : p.status == PropertyStatus::Failed ? "failed"
                                                              : "not judged"},
              {"compared", p.compared},
              {"off", p.off}};
    if (!p.mistake.empty()) j["mistake"] = p.mistake;
    if (!p.where.empty()) j["where"] = p.where;
    props.push_back(j);
  }
  Json out = {{"shader", shader.fragment},
              {"vertex", shader.vertex},
              {"as", std::string(techniqueName(r.technique))},
              {"passed", r.passed()},
              {"properties", props},
              {"warnings", r.warnings}};
  return out.dump(2);
}

std::vector<std::string> describeCheckReport(const CheckReport& r, const std::string& fragment) {
  std::vector<std::string> lines;
  int held = 0;
  for (const PropertyResult& p : r.properties) {
    const char* status = p.status == PropertyStatus::Passed   ? "pass"
                         : p.status == PropertyStatus::Failed ? "FAIL"
                                                              : "skip";
    lines.push_back(fmt::format("{} {}: {}", status, p.name, p.statement));
    held += p.status == PropertyStatus::Passed;
    if (!p.mistake.empty()) lines.push_back("     " + p.mistake);
    if (!p.where.empty()) lines.push_back("     " + p.where);
  }
  lines.push_back(fmt::format("{}: {} of {} properties hold as {}", fragment, held,
                              r.properties.size(), techniqueName(r.technique)));
  return lines;
}

}  // namespace shadelab
