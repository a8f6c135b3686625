// The scenes check's properties are built from (explain/check_scenes.h).
#include "explain/check_scenes.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "base/color.h"
#include "scene/recipes.h"
#include "scene/shapes.h"
#include "scene/surface_maps.h"
#include "scene/transform.h"

namespace shadelab::checking {

bool lit(Technique t) {
  return t == Technique::Diffuse || t == Technique::Phong || t == Technique::BlinnPhong ||
         t == Technique::NormalMap || t == Technique::EnvironmentMap || t == Technique::Fur;
}
bool specular(Technique t) {
  return t == Technique::Phong || t == Technique::BlinnPhong || t == Technique::NormalMap ||
         t == Technique::EnvironmentMap || t == Technique::Fur;
}

Material Maker::material(glm::vec3 color) const {
  Material m{.technique = technique, .color = color};
  if (specular(technique)) m.specular = {0.5f, 0.4f, 0.3f};
  m.shininess = 24.0f;
  m.fragmentShader = shader.fragment;
  m.vertexShader = shader.fragment.empty() ? "" : shader.vertex;
  // A brdf's plumbing (check --as brdf): the lab's vertex stage for a custom material.
  if (technique == Technique::Custom && m.vertexShader.empty())
    m.vertexShader = kCustomVertexShader;
  m.uniforms = uniforms;
  // Fur's lighting is judged on its skin alone, at full brightness; its own properties add
  // shells, strands, root shade, gravity and lag.
  if (technique == Technique::Fur) m.fur = Fur{.shells = 1, .rootShade = 1.0f};
  return m;
}

std::function<bool(Technique)> only(Technique want) {
  return [want](Technique t) { return t == want; };
}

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
Scene floorScene(Material m, glm::vec3 offset) {
  Scene s = emptyScene(offset + glm::vec3(0, 5, 4.5f), offset, 1.0f);
  addNode(s, kSubject, floorMesh(), std::move(m), translate(offset));
  s.lights.push_back(pointLight(offset + glm::vec3(1.2f, 2.95f, 0.6f)));
  return s;
}

Scene sphereScene(const Maker& k, Material m, glm::mat4 local, glm::vec3 light, glm::vec3 eye) {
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
Texture bumpMap(int channels, bool greenDown, glm::vec2 tilt) {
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
                std::function<void(Material&)> tweak) {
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
Scene furSphere(const Maker& k, const std::function<void(Scene&, Material&)>& tweak) {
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

}  // namespace shadelab::checking
