// check's environment-map properties (slides 38-42): reflection, Fresnel, refraction.
#include "explain/property.h"

#include "scene/shapes.h"
#include "scene/transform.h"

namespace shadelab::checking {

namespace {

Property reflection() {
  return {"reflection",
          "the sky is reflected about the normal",
          "the sky is not reflected about the normal: R = reflect(-V, N), V the unit "
          "vector toward the eye",
          only(Technique::EnvironmentMap),
          [](const Maker& k) {
            return skyPlane(k, {0.6f, 0.8f, 3.2f}, 1.4f,
                            rotate(-0.6f, {0, 1, 0}) * rotate(0.9f, {1, 0, 0}),
                            [](Material& m) { m.reflectivity = 0.85f; });
          },
          {"falloff"}};
}

Property fresnel() {
  return {"fresnel",
          "reflectance rises toward grazing angles (Schlick)",
          "Schlick's Fresnel does not rise toward grazing angles: F = F0 + (1 - F0) "
          "(1 - cos theta)^5",
          only(Technique::EnvironmentMap),
          [](const Maker& k) {  // the floor, grazing at its far edge
            return skyPlane(k, {0.3f, 1.1f, 3.0f}, 2.0f, glm::mat4(1.0f), [](Material& m) {
              m.reflectivity = 0.04f;
              m.fresnel = true;
            });
          },
          {"reflection"}};
}

Property refraction() {
  return {"refraction",
          "light entering glass bends by Snell's law",
          "the refraction does not bend by Snell's law entering the glass: T = "
          "refract(-V, N, 1 / ior)",
          only(Technique::EnvironmentMap),
          [](const Maker& k) {
            return skyPlane(k, {0.0f, 0.6f, 3.4f}, 1.4f,
                            rotate(0.5f, {0, 1, 0}) * rotate(1.1f, {1, 0, 0}), [](Material& m) {
                              m.transmission = 1.0f;
                              m.ior = 1.5f;
                            });
          },
          {"falloff"}};
}

}  // namespace

std::vector<Property> environmentProperties() {
  return {reflection(), fresnel(), refraction()};
}

}  // namespace shadelab::checking
