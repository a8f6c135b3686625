// What one pixel sees, term by term (`shadelab probe`): the camera ray through its centre, the
// surface it meets, and for each light the quantities of the shaders' equations — the tracer's
// own, so that the terms are those the reference renders with.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "base/error.h"
#include "base/image.h"
#include "scene/scene.h"

namespace shadelab {

struct LightTerms {
  int light = 0;             // in Scene::lights
  glm::vec3 L{0.0f};         // toward the light, unit
  float distance = 0.0f;     // infinite for a directional light
  float nDotL = 0.0f;        // with the shading normal
  float attenuation = 1.0f;  // 1/d^2 (1 for a directional light)
  float cone = 1.0f;         // a spot's cone factor (1 otherwise)
  float visibility = 1.0f;   // shadows: the fraction of the light that reaches the point
  glm::vec3 diffuse{0.0f};   // albedo * max(N.L, 0) * color * attenuation * cone * visibility
  glm::vec3 specular{0.0f};  // Phong's (or Blinn-Phong's) term, alike
  // A material its own shader shades (PixelProbe::ownShader): the shader's brdf(s, l) for this
  // light, before 1/d^2, cone and visibility, in place of diffuse and specular.
  glm::vec3 brdf{0.0f};
};

struct PixelProbe {
  bool hit = false;  // false: the background (or the sky)
  std::string node;
  int material = -1;
  Technique technique = Technique::Diffuse;  // a custom material's: what it is traced as
  glm::vec3 position{0.0f}, normal{0.0f}, geometric{0.0f}, view{0.0f};  // world space
  glm::vec3 albedo{0.0f};
  glm::vec3 ambient{0.0f};         // the ambient term, where the technique has one
  std::vector<LightTerms> lights;  // each light the technique lights with (diffuse: the first)
  glm::vec3 direct{0.0f};          // ambient + the sum of the terms: the direct lighting
  // Shaded by its own shader on the tracer's hit (explain/probe_shaded.h): each light's brdf,
  // and `direct` what the shader writes there.
  bool ownShader = false;
};

// The camera ray through the centre of pixel (x, y), as the tracer casts its samples.
struct Ray;
Ray pixelRay(const Scene& scene, int width, int height, int x, int y);

class World;

// The pixel (x, y) of a width x height picture, (0, 0) top left as a PNG shows it.
Result<PixelProbe> probePixel(const Scene& scene, int width, int height, int x, int y);
// The same over a world already built for the scene (a Tracer's: Tracer::world).
Result<PixelProbe> probePixel(const Scene& scene, const World& world, int width, int height, int x,
                              int y);
// The terms as lines of text: what it sees, its frame, each light's terms, the direct light
// (`shadelab probe` prints them, the viewer's probe window shows them).
std::vector<std::string> describeProbe(const PixelProbe& p);

}  // namespace shadelab
