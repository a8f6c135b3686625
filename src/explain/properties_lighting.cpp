// check's lighting properties (slides 27-34): where the light falls, in which space, with which
// colors; and the lab's spots, suns and shadows.
#include "explain/property.h"

#include "scene/shapes.h"
#include "scene/transform.h"

namespace shadelab::checking {

namespace {

Property falloff() {
  return {"falloff",
          "irradiance falls as 1/d^2 and with N.L (slide 27)",
          "the floor's irradiance is not I max(N.L, 0) / d^2",
          lit,
          [](const Maker& k) { return floorScene(matte(k)); },
          {},
          diagnoseFalloff};
}

Property worldPosition() {
  return {"world-position",
          "a moved object is lit where it stands",
          "the position is not carried into world space: a moved object is lit as if it "
          "stood at the origin",
          lit,
          [](const Maker& k) {
            return floorScene(matte(k), {2.5f, 0.0f, -1.5f});
          },
          {"falloff"}};
}

Property worldNormal() {
  return {"world-normal",
          "a rotated object is lit by its rotated normal",
          "the normal is not carried into world space: a rotated object is lit as if unrotated",
          lit,
          [](const Maker& k) {
            Scene s = emptyScene({0.3f, 1.0f, 5.0f}, {0, 0, 0}, 0.9f);
            addNode(s, kSubject, createPlane({.halfSize = 1.6f, .subdivisions = 4}), matte(k),
                    rotate(0.45f, {0, 1, 0}) * rotate(1.2f, {1, 0, 0}));
            s.lights.push_back(pointLight({-1.1f, 2.55f, 3.65f}));
            return s;
          },
          {"world-position"}};
}

Property unitNormal() {
  return {"unit-normal",
          "the shading normal is unit length after interpolation and scaling",
          "the normal is not renormalized: its length (not 1 after a scale or interpolation) "
          "scales the light",
          lit,
          [](const Maker& k) {
            return sphereScene(k, matte(k), scale(glm::vec3(0.55f)), {2.1f, 2.1f, 2.8f});
          },
          {"falloff"}};
}

Property normalMatrix() {
  return {"normal-matrix",
          "under a non-uniform scale the normal stays perpendicular to the surface",
          "the normal is transformed by the model matrix, not by its inverse transpose: under a "
          "non-uniform scale it leans off the surface",
          lit,
          [](const Maker& k) {
            return sphereScene(k, matte(k),
                               rotate(0.6f, {0, 0, 1}) * scale(glm::vec3(1.3f, 0.45f, 0.9f)),
                               {1.7f, 2.55f, 2.8f});
          },
          {"unit-normal", "world-normal"}};
}

Property backFaces() {
  return {"back-faces",
          "a back face is lit from its own side",
          "back faces are lit from the wrong side: the normal is not turned toward the "
          "viewer where gl_FrontFacing is false",
          lit,
          [](const Maker& k) {
            Scene s = emptyScene({0.2f, -4.0f, 3.0f}, {0, 0, 0}, 0.9f);
            addNode(s, kSubject, floorMesh(), matte(k), glm::mat4(1.0f));
            s.lights.push_back(pointLight({0.8f, -3.1f, 0.6f}));
            return s;
          },
          {"falloff"}};
}

Property darkSide() {
  return {"dark-side",
          "the side facing away from the light stays dark",
          "the side facing away from the light is lit: N.L is not clamped at 0 (abs(), "
          "or a term added where N.L <= 0)",
          lit,
          [](const Maker& k) {
            Material m = k.material();
            return sphereScene(k, m, glm::mat4(1.0f), {3.7f, 0.85f, -2.3f});
          },
          {"falloff"}};
}

Property colors() {
  return {"colors",
          "each color multiplies all three channels",
          "a color does not reach all three channels: the albedo (material color times "
          "texture), the light's, the ambient or the specular color dropped or reduced to one "
          "component",
          lit,
          [](const Maker& k) {
            Material m = k.material({0.35f, 0.6f, 0.9f});
            if (specular(k.technique)) m.specular = {0.7f, 0.45f, 0.25f};
            m.shininess = 6.0f;  // a wide highlight: its color shows over many pixels
            Scene s = sphereScene(k, m, glm::mat4(1.0f), {-2.1f, 2.55f, 3.1f});
            if (specular(k.technique)) s.ambient = {0.25f, 0.1f, 0.04f};
            return s;
          },
          {"falloff"}};
}

Property highlight() {
  return {"highlight",
          "the highlight follows the mirror direction toward the eye",
          "the highlight is not where the light's mirror direction meets the eye: "
          "R = reflect(-L, N) (Blinn: H = normalize(L + V)), with V the unit vector "
          "from the point to the camera (cameraPos - P, not -P)",
          specular,
          [](const Maker& k) {
            Material m = k.material({0.3f, 0.3f, 0.35f});
            m.specular = glm::vec3(0.6f);
            m.shininess = 30.0f;
            return sphereScene(k, m, glm::mat4(1.0f), {-2.8f, 3.5f, 4.2f}, {1.4f, 0.9f, 3.0f});
          },
          {"falloff"}};
}

Property spot() {
  return {"spot",
          "a spot's cone fades smoothly about its axis",
          "the spot's cone is missing or wrong: it is smoothstep(cos outer, cos inner, "
          "cos theta), theta the angle between the axis and the direction from the light",
          lit,
          [](const Maker& k) {
            Scene s = floorLitBy(k, LightType::Spot, {0.35f, -1.0f, 0.15f});
            s.lights[0].position = {0.3f, 3.1f, 0.0f};
            s.lights[0].angle = 0.55f;
            s.lights[0].softness = 0.6f;
            return s;
          },
          {"falloff"},
          {},
          false};
}

Property directional() {
  return {"directional",
          "a directional light shines along its direction",
          "a directional light is not lit along its direction: L = -direction (toward the "
          "light), with no falloff",
          lit,
          [](const Maker& k) {
            Scene s = floorLitBy(k, LightType::Directional, {0.4f, -1.0f, -0.3f});
            s.lights[0].color = s.lights[0].specular = {0.55f, 0.45f, 0.35f};  // no 1/d^2
            return s;
          },
          {"falloff"},
          {},
          false};
}

Property shadow() {
  return {"shadow",
          "a shadow falls where the light is blocked, and only there",
          "the shadow is in the wrong place: the shadow map is looked up with a point not in "
          "world space, the wrong cube face, or a bias toward the wrong side",
          lit,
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
          false};
}

}  // namespace

std::vector<Property> lightingProperties() {
  return {falloff(),  worldPosition(), worldNormal(), unitNormal(), normalMatrix(), backFaces(),
          darkSide(), colors(),        highlight(),   spot(),       directional(),  shadow()};
}

}  // namespace shadelab::checking
