// The tracer's records: a hit of a material its own shader shades, written as the shader's
// surface entry point reads it (shaders/common/abi.h: SHADELAB_RECORD_*), with every light as
// the tracer's shadow rays find it.
#include <cmath>

#include <glm/geometric.hpp>

#include "trace/records.h"
#include "trace/shading.h"

namespace shadelab {

namespace {

// d uv across the sample's footprint on the hit's triangle: a disc `width` wide across the ray,
// stretched along the slope by 1/cos where the ray meets the triangle at a grazing angle — the
// two axes a GPU's derivatives give a pixel (anisotropic filtering takes both).
glm::vec4 uvFootprint(const Ray& ray, const Hit& h, float width) {
  const Mesh& mesh = h.surface->mesh;
  if (mesh.uvs.empty()) return glm::vec4(0.0f);
  const uint32_t* i = &mesh.indices[size_t(h.triangle) * 3];
  glm::vec3 e1 = mesh.positions[i[1]] - mesh.positions[i[0]];
  glm::vec3 e2 = mesh.positions[i[2]] - mesh.positions[i[0]];
  glm::vec2 d1 = mesh.uvs[i[1]] - mesh.uvs[i[0]], d2 = mesh.uvs[i[2]] - mesh.uvs[i[0]];
  float g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2);
  float det = g11 * g22 - g12 * g12;
  if (!(det > 0.0f)) return glm::vec4(0.0f);
  auto toUv = [&](glm::vec3 w) {  // an in-plane world vector in uv
    float x = glm::dot(e1, w), y = glm::dot(e2, w);
    return ((g22 * x - g12 * y) * d1 + (g11 * y - g12 * x) * d2) / det;
  };
  glm::vec3 n = h.geometric;
  glm::vec3 across = glm::cross(ray.direction, n);
  if (glm::dot(across, across) < 1e-12f)
    across = glm::cross(std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0), n);
  across = glm::normalize(across);
  glm::vec3 along = glm::cross(n, across);
  float c = std::max(std::abs(glm::dot(ray.direction, n)), 0.01f);
  return glm::vec4(toUv(across * width), toUv(along * (width / c)));
}

}  // namespace

bool Shader::recorded(const Hit& h, const Path& path) {
  return path.records && path.records->takes(h.surface->materialIndex);
}

glm::vec3 Shader::record(const Ray& ray, const Hit& h, Path& path) const {
  RecordSink& sink = *path.records;
  glm::vec4* r = sink.add(h.surface->materialIndex, path.pixel, path.weight);
  r[SHADELAB_RECORD_POSITION] = glm::vec4(h.p, h.front ? 1.0f : 0.0f);
  r[SHADELAB_RECORD_NORMAL] = glm::vec4(h.front ? h.n : -h.n, h.uv.x);  // the mesh's side
  r[SHADELAB_RECORD_VIEW] = glm::vec4(-ray.direction, h.uv.y);
  r[SHADELAB_RECORD_TANGENT] = h.tangent;
  r[SHADELAB_RECORD_COLOR] = h.color;
  r[SHADELAB_RECORD_FOOTPRINT] = uvFootprint(ray, h, (path.travelled + h.t) * path.spread);
  for (size_t l = 0; l < size_t(sink.lights()); ++l) {
    const Light& light = lights_[l];
    LightIncidence in = incidence(h, l, path);
    bool sun = std::isinf(in.distance);
    float cone = light.type == LightType::Spot ? spotCone(light, -in.toLight) : 1.0f;
    // Shadow rays toward the lights that reach the hit (the brdf decides what faces it).
    float visible = in.falloff > 0.0f || !scene_.shadows ? visibility(h, light, in, path) : 0.0f;
    r[SHADELAB_RECORD_LIGHT(l)] = glm::vec4(in.toLight, sun ? 1.0f : in.distance * in.distance);
    glm::vec4& shadow = r[SHADELAB_RECORD_SHADOW(size_t(sink.lights()), l)];
    shadow[int(l % 2) * 2] = cone;
    shadow[int(l % 2) * 2 + 1] = visible;
    if (l % 2 == 0) shadow.z = shadow.w = 0.0f;  // the next light's, or none
  }
  return glm::vec3(0.0f);
}

}  // namespace shadelab
