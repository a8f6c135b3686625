// The tracer's shading, term for term as the shaders, one function per technique.
#include "trace/shading.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace shadelab {

namespace {

// A direction around `axis` with density ~ cos^exponent (the Phong lobe: slide 30's glossy
// reflection, "multiple rays in directions close to the reflection vector").
glm::vec3 samplePhongLobe(glm::vec3 axis, float exponent, Pcg32& rng) {
  float cosTheta = std::pow(rng.nextFloat(), 1.0f / (exponent + 1.0f));
  float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
  float phi = 2.0f * 3.14159265f * rng.nextFloat();
  glm::vec3 t = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  glm::vec3 u = glm::normalize(glm::cross(t, axis)), v = glm::cross(axis, u);
  return glm::normalize(sinTheta * std::cos(phi) * u + sinTheta * std::sin(phi) * v +
                        cosTheta * axis);
}

float reflectance(const Material& m, glm::vec3 n, glm::vec3 v) {
  if (!m.fresnel) return m.reflectivity;
  float c = std::clamp(glm::dot(n, v), 0.0f, 1.0f);
  return m.reflectivity + (1.0f - m.reflectivity) * std::pow(1.0f - c, 5.0f);
}

}  // namespace

struct Shader::Shading {
  const Ray& ray;
  const Hit& h;
  const Material& m;
  glm::vec3 albedo;     // color times texture
  glm::vec3 v;          // toward the eye
  Technique technique;  // the material's, or for a custom shader the one it is traced as
};

// One shading function per Technique, in enum order. A custom material's GLSL cannot run here:
// it is shaded as its `traceAs` technique (traceScene refuses one without); the last entry
// is never reached.
const Shader::ShadeFn Shader::kTechniques[] = {
    &Shader::shadeDiffuse,      &Shader::shadePhong,
    &Shader::shadePhong,        &Shader::shadeEnvironmentMap,
    &Shader::shadePlanarMirror, &Shader::shadeNormalMap,
    &Shader::shadeFur,          &Shader::shadePhong};

Shader::Shader(const Scene& scene, const World& world)
    : scene_(scene), world_(world), lights_(exposedLights(scene.lights, scene.exposure)) {
  static_assert(std::size(kTechniques) == size_t(kTechniqueCount));
  if (lights_.size() > size_t(kMaxLights)) lights_.resize(size_t(kMaxLights));
}

glm::vec3 Shader::radiance(const Ray& ray, int depth, bool primary, Path& path) const {
  Hit h;
  ++path.rays;
  return shade(ray, world_.intersect(ray, h) ? &h : nullptr, depth, primary, path);
}

void Shader::radiance16(const bool* active, const Ray* rays, int depth, Path* const* paths,
                        glm::vec3* out) const {
  constexpr int kN = World::kPacket;
  std::array<Hit, kN> hits;
  bool found[kN] = {};
  world_.intersect16(active, rays, hits.data(), found, true);
  // Each lane's shadow rays, light by light: a packet per light.
  bool cast[kN][kMaxLights] = {};
  glm::vec3 from[kMaxLights][kN], to[kMaxLights][kN];
  int lights = int(lights_.size());
  for (int i = 0; i < kN; ++i) {
    if (!active[i]) continue;
    ++paths[i]->rays;
    paths[i]->castFor = nullptr;
    if (!found[i] || !scene_.shadows) continue;
    glm::vec3 f[kMaxLights], t[kMaxLights];
    paths[i]->castFor = &hits[size_t(i)];
    paths[i]->blocked.fill(-1);
    shadowRays(hits[size_t(i)], cast[i], f, t, *paths[i]);
    for (int l = 0; l < lights; ++l) from[l][i] = f[l], to[l][i] = t[l];
  }
  for (int l = 0; l < lights; ++l) {
    bool any = false, lanes[kN], blocked[kN] = {};
    for (int i = 0; i < kN; ++i) any |= lanes[i] = active[i] && found[i] && cast[i][l];
    if (!any) continue;
    world_.occluded16(lanes, from[l], to[l], blocked);
    for (int i = 0; i < kN; ++i) {
      if (!lanes[i]) continue;
      paths[i]->blocked[size_t(l)] = blocked[i] ? 1 : 0;
      ++paths[i]->rays;
      ++paths[i]->shadowRays;
    }
  }
  for (int i = 0; i < kN; ++i) {
    if (!active[i]) continue;
    out[i] = shade(rays[i], found[i] ? &hits[size_t(i)] : nullptr, depth, true, *paths[i]);
    paths[i]->castFor = nullptr;
    paths[i]->incidences = 0;
  }
}

glm::vec3 Shader::shade(const Ray& ray, const Hit* hit, int depth, bool primary, Path& path) const {
  if (!hit) {
    if (!scene_.environment.empty()) return sampleEnvironment(scene_.environment, ray.direction);
    return primary ? scene_.background : glm::vec3(0.0f);
  }
  const Hit& h = *hit;
  if (recorded(h, path)) return record(ray, h, path);
  const Material& m = *h.surface->material;
  glm::vec3 albedo = m.color;
  if (m.texture >= 0) albedo *= sampleTexture(scene_.textures[size_t(m.texture)], h.uv);
  Technique t = tracedAs(m);
  // shaders/common/surface.glsl: vertex colors and emission belong to the surface techniques;
  // the mirror and the fur's shells have neither.
  bool surface = t != Technique::PlanarMirror && t != Technique::Fur;
  if (surface) albedo *= glm::vec3(h.color);
  Shading s{.ray = ray, .h = h, .m = m, .albedo = albedo, .v = -ray.direction, .technique = t};
  glm::vec3 shaded = (this->*kTechniques[size_t(t)])(s, depth, path);
  if (!surface) return shaded;
  glm::vec3 emitted = m.emissive;
  if (m.emissiveMap >= 0) emitted *= sampleTexture(scene_.textures[size_t(m.emissiveMap)], h.uv);
  return shaded + emitted;
}

// What phong() and diffuse() will ask visibility() about at this hit: the point lights (an area
// light draws random numbers, so it stays in its place) that the shading normal faces.
void Shader::shadowRays(const Hit& h, bool* cast, glm::vec3* from, glm::vec3* to,
                        Path& path) const {
  Technique t = tracedAs(*h.surface->material);
  // A material its own shader shades: every light that reaches it, whichever way it faces (its
  // brdf is asked about each, with the visibility).
  bool own = recorded(h, path);
  glm::vec3 n = own ? h.n : shadingNormal(h, t);
  size_t count =
      t == Technique::Diffuse && !own ? std::min<size_t>(1, lights_.size()) : lights_.size();
  path.incidences = count;
  for (size_t l = 0; l < lights_.size(); ++l) {
    cast[l] = false;
    if (l >= count) continue;
    const LightIncidence& in = path.incidence[l] = lightIncidence(lights_[l], h.p);
    if (lights_[l].radius > 0.0f) continue;
    if ((!own && glm::dot(n, in.toLight) <= 0.0f) || in.falloff <= 0.0f) continue;
    cast[l] = true;
    shadowRay(h, in.toLight, in.distance, from[l], to[l]);
  }
}

float specularFactor(bool blinn, glm::vec3 n, glm::vec3 toLight, glm::vec3 toEye, float shininess) {
  float base = blinn ? std::max(0.0f, glm::dot(n, glm::normalize(toLight + toEye)))
                     : std::max(0.0f, glm::dot(toLight, glm::reflect(-toEye, n)));
  // pow(0, s) is 0 for any s > 0: half a lit sphere, without the call.
  return base == 0.0f && shininess > 0.0f ? 0.0f : std::pow(base, shininess);
}

LightIncidence Shader::incidence(const Hit& h, size_t l, const Path& path) const {
  if (path.castFor == &h && l < path.incidences) return path.incidence[l];
  return lightIncidence(lights_[l], h.p);
}

// shaders/common/lights.glsl, term for term.
glm::vec3 Shader::phong(const Shading& s, glm::vec3 n, glm::vec3 albedo, Path& path) const {
  const Hit& h = s.h;
  bool blinn = s.technique == Technique::BlinnPhong;
  glm::vec3 color = scene_.ambient * albedo;
  for (size_t i = 0; i < lights_.size(); ++i) {
    const Light& l = lights_[i];
    LightIncidence in = incidence(h, i, path);
    glm::vec3 L = in.toLight;
    float nl = glm::dot(n, L);
    if (nl <= 0.0f || in.falloff <= 0.0f) continue;
    float visible = visibility(h, l, in, path);
    if (visible <= 0.0f) continue;
    float sp = specularFactor(blinn, n, L, s.v, s.m.shininess);
    color += (albedo * nl * l.color + s.m.specular * sp * l.specular) * in.falloff * visible;
  }
  return color;
}

void Shader::shadowRay(const Hit& h, glm::vec3 toLight, float distance, glm::vec3& from,
                       glm::vec3& to) const {
  from = world_.offset(h, toLight);
  // A directional light's shadow ray reaches past the scene (its size: the world's bounds).
  float reach = std::isinf(distance) ? world_.extent() * 4.0f + 1.0f : distance;
  to = h.p + toLight * reach;
}

bool Shader::occluded(const Hit& h, glm::vec3 toLight, float distance, Path& path) const {
  ++path.rays;
  ++path.shadowRays;
  glm::vec3 from, to;
  shadowRay(h, toLight, distance, from, to);
  return world_.occluded(from, to);
}

// An area light (radius > 0): the fraction of shadow rays that reach it, toward points spread
// evenly (stratified, jittered) over the disc it shows the hit — a sphere's cross-section
// through its centre, or the sun's disc of angular radius `radius`.
float Shader::visibility(const Hit& h, const Light& l, const LightIncidence& in, Path& path) const {
  if (!scene_.shadows) return 1.0f;
  if (!(l.radius > 0.0f)) {
    size_t i = size_t(&l - lights_.data());
    if (path.castFor == &h && i < lights_.size() && path.blocked[i] >= 0)
      return path.blocked[i] ? 0.0f : 1.0f;  // cast with its packet (radiance16)
    return occluded(h, in.toLight, in.distance, path) ? 0.0f : 1.0f;
  }
  glm::vec3 axis = in.toLight;
  glm::vec3 t = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  glm::vec3 u = glm::normalize(glm::cross(t, axis)), v = glm::cross(axis, u);
  int n = std::max(1, scene_.shadowSettings.areaSamples);
  int strata = std::max(1, int(std::sqrt(float(n))));
  bool sun = std::isinf(in.distance);
  float size = sun ? std::tan(std::min(l.radius, 1.0f)) : l.radius;
  int reached = 0;
  for (int k = 0; k < n; ++k) {
    // Shirley and Chiu's concentric map of the jittered cell onto the unit disc.
    float a = 2.0f * (float(k % strata) + path.rng.nextFloat()) / float(strata) - 1.0f;
    float b = 2.0f * (float((k / strata) % strata) + path.rng.nextFloat()) / float(strata) - 1.0f;
    float r, phi;
    if (a * a > b * b) {
      r = a, phi = 0.785398163f * (b / a);
    } else {
      r = b, phi = b == 0.0f ? 0.0f : 1.570796327f - 0.785398163f * (a / b);
    }
    glm::vec3 offset = (u * std::cos(phi) + v * std::sin(phi)) * (r * size);
    if (sun) {
      reached += !occluded(h, glm::normalize(axis + offset), in.distance, path);
    } else {
      glm::vec3 to = l.position + offset - h.p;
      float distance = glm::length(to);
      reached += !occluded(h, to / distance, distance, path);
    }
  }
  return float(reached) / float(n);
}

// shaders/diffuse.frag: slide 27's single light (the first that is on).
glm::vec3 Shader::diffuse(const Hit& h, glm::vec3 albedo, Path& path) const {
  if (lights_.empty()) return glm::vec3(0.0f);
  const Light& l = lights_[0];
  LightIncidence in = incidence(h, 0, path);
  float nl = glm::dot(h.n, in.toLight);
  if (nl <= 0.0f || in.falloff <= 0.0f) return glm::vec3(0.0f);
  float visible = visibility(h, l, in, path);
  if (visible <= 0.0f) return glm::vec3(0.0f);
  return albedo * nl * l.color * in.falloff * visible;
}

// shaders/normalmap.frag's decode and frame.
glm::vec3 Shader::mappedNormal(const Hit& h, const Material& m) const {
  if (m.normalMap < 0) return h.n;
  glm::vec3 t = glm::vec3(h.tangent) - h.n * glm::dot(h.n, glm::vec3(h.tangent));
  if (!(glm::length(t) > 1e-6f)) return h.n;
  t = glm::normalize(t);
  glm::vec3 frontN = h.front ? h.n : -h.n;  // the frame of the front face
  glm::vec3 b = (h.tangent.w < 0.0f ? -1.0f : 1.0f) * glm::cross(frontN, t);
  const Texture& map = scene_.textures[size_t(m.normalMap)];
  glm::vec3 bytes = sampleTexture(map, h.uv, true) * 255.0f;
  glm::vec3 n =
      m.normalDecode == NormalDecode::Slide47 ? bytes / 128.0f - 1.0f : bytes / 127.5f - 1.0f;
  if (map.image.channels == 2) n.z = std::sqrt(std::max(0.0f, 1.0f - n.x * n.x - n.y * n.y));
  if (m.normalGreenDown) n.y = -n.y;
  n.x *= m.normalStrength;
  n.y *= m.normalStrength;
  n = glm::normalize(n);
  glm::vec3 mapped = glm::normalize(n.x * t + n.y * b + n.z * frontN);
  return h.front ? mapped : -mapped;
}

glm::vec3 Shader::bounce(const Hit& h, glm::vec3 direction, int depth, Path& path) const {
  if (depth <= 0)
    return scene_.environment.empty() ? glm::vec3(0.0f)
                                      : sampleEnvironment(scene_.environment, direction);
  float travelled = path.travelled;
  path.travelled += h.t;
  glm::vec3 c = radiance({world_.offset(h, direction), direction}, depth - 1, false, path);
  path.travelled = travelled;
  return c;
}

glm::vec3 Shader::weighted(const Hit& h, glm::vec3 direction, int depth, glm::vec3 weight,
                           Path& path) const {
  glm::vec3 before = path.weight;
  path.weight *= weight;
  glm::vec3 c = bounce(h, direction, depth, path);
  path.weight = before;
  return c;
}

// What the rasterizer fakes, for real: the whole scene in the mirror direction (or a sample of
// the glossy lobe around it), mixed with the lit surface by the reflectance.
glm::vec3 Shader::reflected(const Shading& s, glm::vec3 n, glm::vec3 surface, int depth,
                            Path& path) const {
  float f = reflectance(s.m, n, s.v);
  if (f <= 0.0f) return surface;
  glm::vec3 r = glm::reflect(s.ray.direction, n);
  if (s.m.glossiness > 0.0f) {
    glm::vec3 g = samplePhongLobe(r, s.m.glossiness, path.rng);
    if (glm::dot(g, n) > 0.0f) r = g;  // below the surface: keep the mirror direction
  }
  return glm::mix(surface, weighted(s.h, r, depth, glm::vec3(f), path), f);
}

glm::vec3 Shader::shadeDiffuse(const Shading& s, int, Path& path) const {
  return diffuse(s.h, s.albedo, path);
}

glm::vec3 Shader::shadePhong(const Shading& s, int, Path& path) const {
  return phong(s, s.h.n, s.albedo, path);
}

glm::vec3 Shader::shadeNormalMap(const Shading& s, int, Path& path) const {
  return phong(s, mappedNormal(s.h, s.m), s.albedo, path);
}

// fur.frag: darker toward the roots, the skin (shell 0) darkest.
glm::vec3 Shader::shadeFur(const Shading& s, int, Path& path) const {
  return phong(s, s.h.n, s.albedo * glm::mix(s.m.fur.rootShade, 1.0f, s.h.surface->height), path);
}

// envmap.frag, with the whole scene reflected, and refraction in and out of solids.
glm::vec3 Shader::shadeEnvironmentMap(const Shading& s, int depth, Path& path) const {
  glm::vec3 n = s.h.n;
  glm::vec3 surface = phong(s, n, s.albedo, path);
  if (s.m.transmission > 0.0f) {
    float eta = s.h.front ? 1.0f / s.m.ior : s.m.ior;  // entering, or leaving the solid
    glm::vec3 t = glm::refract(s.ray.direction, n, eta);
    // What the light through weighs in the picture: the transmission, times what reflected()
    // then leaves of the surface.
    float f = reflectance(s.m, n, s.v);
    glm::vec3 weight(s.m.transmission * (f > 0.0f ? 1.0f - f : 1.0f));
    glm::vec3 through = glm::length(t) > 0.0f
                            ? weighted(s.h, glm::normalize(t), depth, weight, path)
                            : weighted(s.h, glm::reflect(s.ray.direction, n), depth, weight, path);
    surface = glm::mix(surface, through, s.m.transmission);
  }
  return reflected(s, n, surface, depth, path);
}

// mirror.frag: a mirror reflects from its front only.
glm::vec3 Shader::shadePlanarMirror(const Shading& s, int depth, Path& path) const {
  glm::vec3 surface = phong(s, s.h.n, s.albedo, path);
  return s.h.front ? reflected(s, s.h.n, surface, depth, path) : surface;
}

}  // namespace shadelab
