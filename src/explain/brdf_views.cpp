// The BRDF lab's pictures: a sphere and a lobe drawn by the rasterizer, a teapot traced.
#include "explain/brdf_views.h"

#include <algorithm>
#include <cmath>

#include <glm/trigonometric.hpp>

#include "explain/plot_canvas.h"
#include "explain/shaded_trace.h"
#include "raster/renderer.h"

namespace shadelab {

namespace {

// Dark violet through red to pale yellow: how much of the largest value a point of the lobe is.
glm::vec4 heat(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  glm::vec3 a(0.10f, 0.05f, 0.35f), b(0.85f, 0.20f, 0.25f), c(1.0f, 0.92f, 0.55f);
  glm::vec3 rgb = t < 0.5f ? glm::mix(a, b, t * 2.0f) : glm::mix(b, c, t * 2.0f - 1.0f);
  return {rgb, 1.0f};
}

Result<Image8> draw(const Scene& scene, const std::string& shaderDir, int size) {
  auto renderer = Renderer::create({.shaderDir = shaderDir, .width = size, .height = size});
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(scene); !r) return r.error();
  renderer->render(scene);
  return renderer->readback();
}

Scene lobeScene(const BrdfPlotData& data) {
  Scene scene;
  int mesh = scene.addMesh(lobeMesh(data));
  int material = scene.addMaterial({.technique = Technique::Diffuse});
  scene.root.add({.name = "lobe", .mesh = mesh, .material = material});
  scene.camera = {.eye = {2.3f, -2.9f, 2.0f},
                  .target = {0.0f, 0.0f, 0.35f},
                  .up = {0.0f, 0.0f, 1.0f},
                  .fovY = 0.6f};
  scene.lights = {{.color = glm::vec3(0.85f),
                   .specular = glm::vec3(0.0f),
                   .type = LightType::Directional,
                   .direction = glm::vec3(-1.0f, 2.0f, -2.5f)}};
  scene.ambient = glm::vec3(0.22f);
  scene.background = glm::vec3(0.0087f, 0.0094f, 0.0137f);
  return scene;
}

// The frame drawn over the lobe: N, L and the horizon's circle, projected as the camera sees them.
void drawFrame(Image8& picture, const Camera& camera) {
  Canvas c{std::move(picture)};
  glm::mat4 toClip = camera.projection(1.0f) * camera.view();
  auto at = [&](glm::vec3 p) {
    glm::vec4 q = toClip * glm::vec4(p, 1.0f);
    return glm::vec2((q.x / q.w + 1.0f) * 0.5f * float(c.image.width),
                     (1.0f - q.y / q.w) * 0.5f * float(c.image.height));
  };
  for (int a = 0; a < 360; a += 6) {
    float t0 = glm::radians(float(a)), t1 = glm::radians(float(a + 3));
    c.line(at({std::cos(t0), std::sin(t0), 0.0f}), at({std::cos(t1), std::sin(t1), 0.0f}),
           {120, 124, 140});
  }
  c.line(at(glm::vec3(0.0f)), at({0.0f, 0.0f, 1.2f}), {200, 200, 210}, 1.5f);
  c.text(int(at({0.0f, 0.0f, 1.25f}).x) - 3, int(at({0.0f, 0.0f, 1.25f}).y) - 10, "N",
         {200, 200, 210});
  glm::vec3 L = directionAt(kLobeIncidence, 180.0f) * 1.2f;
  c.line(at(glm::vec3(0.0f)), at(L), {250, 200, 90}, 1.5f);
  c.text(int(at(L).x) - 8, int(at(L).y) - 10, "L", {250, 200, 90});
  picture = std::move(c.image);
}

}  // namespace

Mesh lobeMesh(const BrdfPlotData& data) {
  float top = 0.0f;
  for (const glm::vec3& v : data.lobe)
    if (std::isfinite(luminance(v))) top = std::max(top, luminance(v));
  Mesh m;
  const int row = kLobeSegments + 1;
  for (int r = 0; r <= kLobeRings; ++r)
    for (int s = 0; s <= kLobeSegments; ++s) {
      float v = luminance(data.lobe[size_t(r * row + s)]);
      float t = top > 0.0f && std::isfinite(v) ? std::max(v, 0.0f) / top : 0.0f;
      m.positions.push_back(lobeDirection(r, s) * std::max(t, 1e-4f));
      m.uvs.emplace_back(float(s) / kLobeSegments, float(r) / kLobeRings);
      m.colors.push_back(heat(t));
    }
  for (int r = 0; r < kLobeRings; ++r)
    for (int s = 0; s < kLobeSegments; ++s) {
      uint32_t a = uint32_t(r * row + s), b = a + uint32_t(row), c = b + 1, d = a + 1;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  computeNormals(m);
  return m;
}

Result<Image8> litSphere(const Scene& sphere, const std::string& shaderDir, int size) {
  return draw(sphere, shaderDir, size);
}

Result<Image8> lobePicture(const BrdfPlotData& data, const std::string& shaderDir, int size) {
  Scene scene = lobeScene(data);
  auto picture = draw(scene, shaderDir, size);
  if (!picture) return picture.error();
  drawFrame(*picture, scene.camera);
  return picture;
}

Result<Image8> tracedTeapot(const Scene& teapot, const std::string& shaderDir, int size, int spp,
                            std::vector<std::string>* notes) {
  auto traced =
      traceShaded(teapot, {.width = size, .height = size, .spp = spp}, shaderDir, notes, true);
  if (!traced) return traced.error();
  return std::move(traced->image);
}

}  // namespace shadelab
