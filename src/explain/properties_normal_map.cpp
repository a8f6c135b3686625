// check's normal-map properties (slides 43-50): the map's decoding and its tangent frame.
#include "explain/property.h"

#include "scene/mesh.h"
#include "scene/shapes.h"
#include "scene/transform.h"

namespace shadelab::checking {

namespace {

Property mapDecode() {
  return {"map-decode",
          "the map's texels decode to tangent-space directions",
          "the map's texels are not decoded into directions: n = texel * 2 - 1 (bytes: "
          "x / 127.5 - 1), z out of the surface",
          only(Technique::NormalMap),
          [](const Maker& k) { return bumpScene(k, bumpMap(3), glm::mat4(1.0f), bumpPlane()); },
          {"falloff"}};
}

Property twoChannel() {
  return {"two-channel",
          "a two-channel map's z is rebuilt (slide 48)",
          "a two-channel map's z is not rebuilt as sqrt(1 - x^2 - y^2)",
          only(Technique::NormalMap),
          [](const Maker& k) {
            return bumpScene(k, bumpMap(2, false, {0.6f, -0.45f}), glm::mat4(1.0f), bumpPlane());
          },
          {"map-decode"}};
}

Property mapRotated() {
  return {"map-rotated",
          "a rotated object's bumps turn with it",
          "the tangent frame is not carried into world space: a rotated object's bumps "
          "are lit as if it were unrotated",
          only(Technique::NormalMap),
          [](const Maker& k) {
            return bumpScene(k, bumpMap(3), rotate(2.2f, {0, 1, 0}) * rotate(-0.4f, {1, 0, 0}),
                             bumpPlane());
          },
          {"map-decode"}};
}

Property uvMirrored() {
  return {"uv-mirrored",
          "where the UVs are mirrored, the bumps are not inside out",
          "tangent handedness is ignored: where the UVs are mirrored (tangent w = -1) the "
          "bitangent must be w * cross(N, T)",
          only(Technique::NormalMap),
          [](const Maker& k) {
            Mesh mesh = bumpPlane();
            for (glm::vec2& uv : mesh.uvs) uv.x = 1.0f - uv.x;
            computeTangents(mesh);
            return bumpScene(k, bumpMap(3), glm::mat4(1.0f), std::move(mesh));
          },
          {"map-decode"}};
}

Property mirroredObject() {
  return {"mirrored-object",
          "a mirrored object's bumps are not inside out",
          "a mirrored object (negative scale) keeps its tangent's handedness: it must "
          "flip where the model matrix's determinant is negative",
          only(Technique::NormalMap),
          [](const Maker& k) {
            return bumpScene(k, bumpMap(3), scale({-1.0f, 1.0f, 1.0f}), bumpPlane());
          },
          {"map-decode"}};
}

Property mapBackFace() {
  return {"map-back-face",
          "a back face's mapped normal faces the viewer",
          "a back face is lit by its front's mapped normal: it must be turned toward the "
          "viewer where gl_FrontFacing is false",
          only(Technique::NormalMap),
          [](const Maker& k) {
            Scene s = bumpScene(k, bumpMap(3), glm::mat4(1.0f), bumpPlane());
            s.camera.eye = {0.0f, -3.2f, 2.6f};
            s.lights[0].position = {-2.7f, -2.0f, 1.35f};
            return s;
          },
          {"map-decode"}};
}

Property greenDown() {
  return {"green-down",
          "a DirectX (green-down) map lights as its OpenGL twin",
          "a DirectX (green-down) map's y is not flipped",
          only(Technique::NormalMap),
          [](const Maker& k) {
            return bumpScene(k, bumpMap(3, true), glm::mat4(1.0f), bumpPlane(),
                             [](Material& m) { m.normalGreenDown = true; });
          },
          {"map-decode"}};
}

Property strength() {
  return {"strength",
          "normalStrength scales the bumps' slope",
          "normalStrength does not scale the map's x and y alike (and only them)",
          only(Technique::NormalMap),
          [](const Maker& k) {
            return bumpScene(k, bumpMap(3), glm::mat4(1.0f), bumpPlane(),
                             [](Material& m) { m.normalStrength = 0.4f; });
          },
          {"map-decode"}};
}

Property skewedTangents() {
  return {"skewed-tangents",
          "a tangent not perpendicular to the normal is made so",
          "the tangent is not made perpendicular to the normal (Gram-Schmidt: T - N "
          "dot(N, T)) before the frame is built",
          only(Technique::NormalMap),
          [](const Maker& k) {
            Mesh mesh = bumpPlane();
            for (size_t i = 0; i < mesh.tangents.size(); ++i) {
              glm::vec3 t = glm::normalize(glm::vec3(mesh.tangents[i]) + 0.7f * mesh.normals[i]);
              mesh.tangents[i] = glm::vec4(t, mesh.tangents[i].w);
            }
            return bumpScene(k, bumpMap(3), glm::mat4(1.0f), std::move(mesh));
          },
          {"map-decode"}};
}

}  // namespace

std::vector<Property> normalMapProperties() {
  return {mapDecode(),   twoChannel(), mapRotated(), uvMirrored(),    mirroredObject(),
          mapBackFace(), greenDown(),  strength(),   skewedTangents()};
}

}  // namespace shadelab::checking
