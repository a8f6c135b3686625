// check's shell-fur properties (slides 54-60): shells, strands, root shade, gravity, lag.
#include "explain/property.h"

#include "scene/mesh.h"
#include "scene/shapes.h"
#include "scene/transform.h"

namespace shadelab::checking {

namespace {

Property rootShade() {
  return {"root-shade",
          "the skin is shaded darker by rootShade (shell 0: h = 0)",
          "the skin is not darkened by rootShade: the albedo is mix(rootShade, 1, h), h "
          "= shell / shellCount, 0 at the skin",
          only(Technique::Fur),
          [](const Maker& k) {
            Material m = matte(k);
            m.fur.rootShade = 0.45f;
            return floorScene(m);
          },
          {"falloff"}};
}

Property shells() {
  return {"shells",
          "shell i stands i / shells of the fur's length out along the normal",
          "the shells do not stand out along the normal by h * length (model units, before the "
          "model matrix), or are shaded with another h than shell / shellCount",
          only(Technique::Fur),
          [](const Maker& k) { return furSphere(k); },
          {"falloff"}};
}

Property strands() {
  return {"strands",
          "a shell shows only where a strand reaches above its height",
          "the strands do not end at their length: shell i must be discarded where the "
          "strand texture (at uv * strandScale) is at most h = i / shells",
          only(Technique::Fur),
          [](const Maker& k) {
            Scene s = emptyScene({0.0f, 3.0f, 2.6f}, {0, 0, 0}, 0.8f);
            Material m = matte(k);
            m.fur = Fur{.shells = 8,
                        .length = 0.5f,
                        .strands = s.addTexture(strandTexture(
                            {0.355f, 0.855f, 0.605f, 0.23f, 0.98f, 0.355f, 0.73f, 0.48f, 0.605f})),
                        .strandScale = 2.0f,
                        .rootShade = 0.3f};  // each shell its own brightness
            addNode(s, kSubject, createPlane({.halfSize = 1.5f, .subdivisions = 4}), std::move(m),
                    glm::mat4(1.0f));
            s.lights.push_back(pointLight({0.8f, 2.6f, 1.4f}));
            return s;
          },
          {"shells"}};
}

Property gravity() {
  return {"gravity",
          "gravity bends the tips by g h^2 (slide 60), the roots not at all",
          "gravity does not bend the shells by gravity * h^2 in world space (linear in h, "
          "in model space, or not at all)",
          only(Technique::Fur),
          [](const Maker& k) {
            return furSphere(k, [](Scene&, Material& m) { m.fur.gravity = {0.3f, -0.25f, 0.0f}; });
          },
          {"shells"}};
}

Property lag() {
  return {"lag",
          "shell i takes the pose of i / lagShells steps ago (slide 59)",
          "the shells do not lag: shell i must be placed by the past model matrix i / lagShells "
          "steps back (prevMat), not by the current one",
          only(Technique::Fur),
          [](const Maker& k) {
            return furSphere(k, [](Scene& s, Material& m) {
              m.fur.lagShells = 2;
              std::vector<glm::mat4>& past = s.pastWorlds[kSubject];
              for (int i = 0; i < kFurHistory; ++i)  // newest first: the node moved right
                past.push_back(translate({-0.06f * float(i), 0.0f, 0.0f}) * scale(glm::vec3(0.8f)));
            });
          },
          {"shells"}};
}

}  // namespace

std::vector<Property> furProperties() {
  return {rootShade(), shells(), strands(), gravity(), lag()};
}

}  // namespace shadelab::checking
