// One pixel's terms (trace/probe.h), from the tracer's world and equations.
#include "trace/probe.h"

#include <cmath>

#include <fmt/format.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "base/color.h"
#include "base/pcg.h"
#include "trace/shading.h"
#include "trace/world.h"

namespace shadelab {

Ray pixelRay(const Scene& scene, int width, int height, int x, int y) {
  glm::mat4 inverse =
      glm::inverse(scene.camera.projection(float(width) / float(height)) * scene.camera.view());
  return cameraRay(inverse, {(float(x) + 0.5f) / float(width) * 2.0f - 1.0f,
                             1.0f - (float(y) + 0.5f) / float(height) * 2.0f});
}

namespace {

// Light l's terms at the hit, as shaders/common/lights.glsl computes them.
LightTerms terms(const Shader& shader, const Hit& h, const PixelProbe& p, const Material& m,
                 const Light& l, Pcg32& rng) {
  LightIncidence in = lightIncidence(l, h.p);
  LightTerms t{.L = in.toLight, .distance = in.distance};
  t.nDotL = glm::dot(p.normal, in.toLight);
  t.attenuation = std::isinf(in.distance) ? 1.0f : 1.0f / (in.distance * in.distance);
  t.cone = l.type == LightType::Spot ? spotCone(l, -in.toLight) : 1.0f;
  if (t.nDotL <= 0.0f || in.falloff <= 0.0f) return t;
  Path path{rng};
  t.visibility = shader.visibility(h, l, in, path);
  float k = in.falloff * t.visibility;
  t.diffuse = p.albedo * t.nDotL * l.color * k;
  bool phong = p.technique == Technique::Phong || p.technique == Technique::BlinnPhong ||
               p.technique == Technique::NormalMap;
  if (!phong) return t;
  float sp =
      specularFactor(p.technique == Technique::BlinnPhong, p.normal, t.L, p.view, m.shininess);
  t.specular = m.specular * sp * l.specular * k;
  return t;
}

}  // namespace

Result<PixelProbe> probePixel(const Scene& scene, int width, int height, int x, int y) {
  World world;
  if (auto r = world.build(scene); !r) return r.error();
  return probePixel(scene, world, width, height, x, y);
}

Result<PixelProbe> probePixel(const Scene& scene, const World& world, int width, int height, int x,
                              int y) {
  if (width < 1 || height < 1 || x < 0 || y < 0 || x >= width || y >= height)
    return makeError("pixel {},{}: expected 0..{} and 0..{} in a {}x{} picture", x, y, width - 1,
                     height - 1, width, height);
  Shader shader(scene, world);
  Ray ray = pixelRay(scene, width, height, x, y);
  Hit h;
  PixelProbe p;
  p.view = -ray.direction;
  if (!world.intersect(ray, h)) return p;
  const Material& m = *h.surface->material;
  p.hit = true;
  p.node = h.surface->node;
  p.material = h.surface->materialIndex;
  p.technique = tracedAs(m);
  p.position = h.p;
  p.geometric = h.geometric;
  p.normal = shader.shadingNormal(h, p.technique);
  p.albedo = m.color;
  if (m.texture >= 0) p.albedo *= sampleTexture(scene.textures[size_t(m.texture)], h.uv);
  if (p.technique != Technique::PlanarMirror && p.technique != Technique::Fur)
    p.albedo *= glm::vec3(h.color);
  bool lit = p.technique != Technique::EnvironmentMap && p.technique != Technique::PlanarMirror;
  if (lit && p.technique != Technique::Diffuse) p.ambient = scene.ambient * p.albedo;
  p.direct = p.ambient;
  Pcg32 rng(uint64_t(y) * uint64_t(width) + uint64_t(x));
  std::vector<Light> exposed = exposedLights(scene.lights, scene.exposure);
  int seen = 0;
  for (size_t i = 0; i < scene.lights.size() && lit; ++i) {
    if (!scene.lights[i].enabled) continue;
    if (seen >= kMaxLights || (p.technique == Technique::Diffuse && seen > 0)) break;
    LightTerms t = terms(shader, h, p, m, exposed[size_t(seen++)], rng);
    t.light = int(i);
    p.direct += t.diffuse + t.specular;
    p.lights.push_back(t);
  }
  return p;
}

std::vector<std::string> describeProbe(const PixelProbe& p) {
  auto v3 = [](glm::vec3 v) { return fmt::format("({:.4f}, {:.4f}, {:.4f})", v.x, v.y, v.z); };
  if (!p.hit) return {"the background"};
  std::vector<std::string> lines = {
      fmt::format("node '{}', material {}, {}", p.node, p.material, techniqueName(p.technique)),
      fmt::format("  position {}  normal {}  geometric {}  view {}", v3(p.position), v3(p.normal),
                  v3(p.geometric), v3(p.view)),
      fmt::format("  albedo {}  ambient {}", v3(p.albedo), v3(p.ambient))};
  for (const LightTerms& t : p.lights) {
    lines.push_back(fmt::format(
        "  light {}: L {} distance {:.4f} N.L {:.4f} 1/d^2 {:.5f} cone {:.3f} visible {:.3f}",
        t.light, v3(t.L), t.distance, t.nDotL, t.attenuation, t.cone, t.visibility));
    if (p.ownShader)
      lines.push_back(fmt::format("           brdf {} (its shader's)  x 1/d^2 x cone x visible {}",
                                  v3(t.brdf), v3(t.diffuse)));
    else
      lines.push_back(
          fmt::format("           diffuse {} specular {}", v3(t.diffuse), v3(t.specular)));
  }
  lines.push_back(p.ownShader
                      ? fmt::format("  shaded by its own shader {}", v3(p.direct))
                      : fmt::format("  direct light (ambient + the terms) {}", v3(p.direct)));
  return lines;
}

}  // namespace shadelab
