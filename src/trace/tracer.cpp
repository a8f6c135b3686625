// The reference tracer: Embree for hits, the shaders' equations for shading, Whitted-style
// recursion for what the rasterizer can only approximate.
#include "trace/tracer.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "base/color.h"
#include "base/pcg.h"

namespace shadelab {

namespace {

// One node's mesh in world space, with what shading needs per vertex; a fur shell too.
struct Surface {
  const Material* material = nullptr;
  Mesh mesh;
  int shell = 0;        // fur: 0 is the skin
  float height = 0.0f;  // fur: the shell's height h = shell / shells
  const Texture* strands = nullptr;
};

struct World {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Surface> surfaces;  // by Embree geometry ID; not resized once geometry exists
  float epsilon = 1e-4f;          // ray offset, scaled to the scene
  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  ~World() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

const Material kDefault{};

glm::vec3 sampleTexture(const Texture& t, glm::vec2 uv, bool raw = false);

// A fur shell lets rays through where no strand reaches its height (fur.frag's discard).
void shellFilter(const RTCFilterFunctionNArguments* args) {
  const Surface& s = *static_cast<const Surface*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    float u = RTCHitN_u(args->hit, args->N, i), v = RTCHitN_v(args->hit, args->N, i);
    const uint32_t* idx = &s.mesh.indices[size_t(prim) * 3];
    glm::vec2 uv =
        (1.0f - u - v) * s.mesh.uvs[idx[0]] + u * s.mesh.uvs[idx[1]] + v * s.mesh.uvs[idx[2]];
    float strand = sampleTexture(*s.strands, uv * s.material->fur.strandScale, true).x;
    if (strand <= s.height) args->valid[i] = 0;
  }
}

// Every drawn node's mesh in world space; a furry node adds its shells (fur.vert's geometry:
// pushed out along the normal, posed i / lagShells steps back, the tips bent by gravity).
std::vector<Surface> collectSurfaces(const Scene& scene) {
  std::vector<Surface> out;
  traverse(scene.root, [&](const Node& node, const glm::mat4& world) {
    if (node.mesh < 0) return;
    const Material* m = node.material >= 0 ? &scene.materials[size_t(node.material)] : &kDefault;
    const Mesh& mesh = scene.meshes[size_t(node.mesh)];
    out.push_back({.material = m, .mesh = mesh});
    transformMesh(out.back().mesh, world);
    const Fur& fur = m->fur;
    if (fur.shells <= 1 || fur.strands < 0) return;
    auto past = scene.pastWorlds.find(node.name);
    for (int shell = 1; shell < fur.shells; ++shell) {
      size_t k = size_t(std::min(shell / std::max(1, fur.lagShells), kFurHistory - 1));
      glm::mat4 pose = world;
      if (past != scene.pastWorlds.end() && !past->second.empty())
        pose = past->second[std::min(k, past->second.size() - 1)];
      Surface s{.material = m,
                .mesh = mesh,
                .shell = shell,
                .height = float(shell) / float(fur.shells),
                .strands = &scene.textures[size_t(fur.strands)]};
      float offset = float(shell) * fur.length / float(fur.shells);
      for (size_t i = 0; i < s.mesh.positions.size(); ++i)
        s.mesh.positions[i] += offset * s.mesh.normals[i];
      transformMesh(s.mesh, pose);
      for (glm::vec3& p : s.mesh.positions) p += fur.gravity * s.height * s.height;
      out.push_back(std::move(s));
    }
  });
  return out;
}

Result<void> buildWorld(const Scene& scene, World& w) {
  w.device = rtcNewDevice(nullptr);
  if (!w.device)
    return makeError("Embree: cannot create a device (error {})", int(rtcGetDeviceError(nullptr)));
  w.scene = rtcNewScene(w.device);
  w.surfaces = collectSurfaces(scene);
  Bounds all{glm::vec3(1e30f), glm::vec3(-1e30f)};
  for (size_t id = 0; id < w.surfaces.size(); ++id) {
    Surface& s = w.surfaces[id];
    if (s.mesh.triangleCount() == 0) continue;
    Bounds b = computeBounds(s.mesh);
    all.min = glm::min(all.min, b.min);
    all.max = glm::max(all.max, b.max);
    RTCGeometry g = rtcNewGeometry(w.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), s.mesh.vertexCount()));
    for (size_t i = 0; i < s.mesh.vertexCount(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + size_t(k)] = s.mesh.positions[i][k];
    auto* idx = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t),
                                s.mesh.triangleCount()));
    std::copy(s.mesh.indices.begin(), s.mesh.indices.end(), idx);
    if (s.shell > 0) {
      rtcSetGeometryUserData(g, &s);
      rtcSetGeometryIntersectFilterFunction(g, shellFilter);
      rtcSetGeometryOccludedFilterFunction(g, shellFilter);
    }
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(w.scene, g, unsigned(id));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(w.scene);
  if (rtcGetDeviceError(w.device) != RTC_ERROR_NONE)
    return makeError("Embree: the scene could not be built (error {})",
                     int(rtcGetDeviceError(w.device)));
  if (all.max.x >= all.min.x) w.epsilon = 1e-5f * std::max(glm::length(all.size()), 1.0f);
  return {};
}

// Bilinear, repeating; sRGB textures decoded to linear as the GPU does.
glm::vec3 sampleTexture(const Texture& t, glm::vec2 uv, bool raw) {
  const Image8& im = t.image;
  float fx = (uv.x - std::floor(uv.x)) * float(im.width) - 0.5f;
  float fy = (uv.y - std::floor(uv.y)) * float(im.height) - 0.5f;
  int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  float ax = fx - float(x0), ay = fy - float(y0);
  auto texel = [&](int x, int y) {
    x = ((x % im.width) + im.width) % im.width;
    y = ((y % im.height) + im.height) % im.height;
    const uint8_t* p = im.at(x, y);
    glm::vec3 c;
    for (int k = 0; k < 3; ++k) {
      uint8_t v = p[std::min(k, im.channels - 1)];
      if (im.channels == 2 && k == 2) v = 0;  // RG maps have no blue
      c[k] = !raw && t.srgb ? srgb8ToLinear(v) : float(v) / 255.0f;
    }
    return c;
  };
  return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), ax),
                  glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), ax), ay);
}

struct Ray {
  glm::vec3 origin, direction;
};

// One camera sample's walk: its random numbers and how many rays it cast.
struct Path {
  Pcg32& rng;
  uint64_t rays = 0;
};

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

struct Hit {
  const Surface* surface = nullptr;
  float t = 0.0f;
  glm::vec3 p, n, geometric;  // n: interpolated, both facing the ray
  glm::vec2 uv;
  glm::vec4 tangent{0.0f};
  bool front = true;
};

class Tracer {
 public:
  Tracer(const Scene& scene, const World& world, const TraceDesc& desc)
      : scene_(scene), world_(world), desc_(desc) {
    for (const PointLight& l : scene.lights)
      if (l.enabled && lights_.size() < size_t(kMaxLights)) lights_.push_back(l);
  }

  glm::vec3 radiance(const Ray& ray, int depth, bool primary, Path& path) const {
    Hit h;
    ++path.rays;
    if (!intersect(ray, h)) {
      if (!scene_.environment.empty()) return sampleEnvironment(scene_.environment, ray.direction);
      return primary ? scene_.background : glm::vec3(0.0f);
    }
    return shade(ray, h, depth, path);
  }

 private:
  bool intersect(const Ray& ray, Hit& h) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = ray.origin.x;
    rh.ray.org_y = ray.origin.y;
    rh.ray.org_z = ray.origin.z;
    rh.ray.dir_x = ray.direction.x;
    rh.ray.dir_y = ray.direction.y;
    rh.ray.dir_z = ray.direction.z;
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = INFINITY;
    rh.ray.mask = 0xFFFFFFFF;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(world_.scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    const Surface& s = world_.surfaces[rh.hit.geomID];
    const uint32_t* i = &s.mesh.indices[size_t(rh.hit.primID) * 3];
    float u = rh.hit.u, v = rh.hit.v, w = 1.0f - u - v;
    h.surface = &s;
    h.t = rh.ray.tfar;
    h.p = ray.origin + ray.direction * h.t;
    h.n = glm::normalize(w * s.mesh.normals[i[0]] + u * s.mesh.normals[i[1]] +
                         v * s.mesh.normals[i[2]]);
    h.uv = w * s.mesh.uvs[i[0]] + u * s.mesh.uvs[i[1]] + v * s.mesh.uvs[i[2]];
    if (!s.mesh.tangents.empty())
      h.tangent = w * s.mesh.tangents[i[0]] + u * s.mesh.tangents[i[1]] + v * s.mesh.tangents[i[2]];
    h.geometric = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
    h.front = glm::dot(h.geometric, ray.direction) < 0.0f;  // as gl_FrontFacing
    if (!h.front) {
      h.n = -h.n;
      h.geometric = -h.geometric;
    }
    return true;
  }

  bool occluded(glm::vec3 from, glm::vec3 to) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    glm::vec3 d = to - from;
    RTCRay r{};
    r.org_x = from.x;
    r.org_y = from.y;
    r.org_z = from.z;
    r.dir_x = d.x;
    r.dir_y = d.y;
    r.dir_z = d.z;
    r.tnear = 0.0f;
    r.tfar = 1.0f - 1e-4f;
    r.mask = 0xFFFFFFFF;
    rtcOccluded1(world_.scene, &context, &r);
    return r.tfar < 0.0f;
  }

  glm::vec3 offset(const Hit& h, glm::vec3 direction) const {
    return h.p +
           h.geometric * (glm::dot(direction, h.geometric) > 0.0f ? 1.0f : -1.0f) * world_.epsilon;
  }

  // shaders/common/lights.glsl, term for term.
  glm::vec3 phong(const Hit& h, glm::vec3 n, glm::vec3 v, glm::vec3 albedo, const Material& m,
                  Path& path) const {
    glm::vec3 color = scene_.ambient * albedo;
    for (const PointLight& l : lights_) {
      glm::vec3 toLight = l.position - h.p;
      float d = glm::length(toLight);
      glm::vec3 L = toLight / d;
      float nl = glm::dot(n, L);
      if (nl <= 0.0f) continue;
      if (scene_.shadows && (++path.rays, occluded(offset(h, L), l.position))) continue;
      float s = m.blinnPhong
                    ? std::pow(std::max(0.0f, glm::dot(n, glm::normalize(L + v))), m.shininess)
                    : std::pow(std::max(0.0f, glm::dot(L, glm::reflect(-v, n))), m.shininess);
      color += (albedo * nl * l.color + m.specular * s * l.specular) / (d * d);
    }
    return color;
  }

  // shaders/diffuse.frag: slide 27's single light (the first that is on).
  glm::vec3 diffuse(const Hit& h, glm::vec3 albedo, Path& path) const {
    if (lights_.empty()) return glm::vec3(0.0f);
    const PointLight& l = lights_[0];
    glm::vec3 toLight = l.position - h.p;
    float d = glm::length(toLight);
    float nl = glm::dot(h.n, toLight / d);
    if (nl <= 0.0f) return glm::vec3(0.0f);
    if (scene_.shadows && (++path.rays, occluded(offset(h, toLight / d), l.position)))
      return glm::vec3(0.0f);
    return albedo * nl * l.color / (d * d);
  }

  // shaders/normalmap.frag's decode and frame.
  glm::vec3 mappedNormal(const Hit& h, const Material& m) const {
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

  float reflectance(const Material& m, glm::vec3 n, glm::vec3 v) const {
    if (!m.fresnel) return m.reflectivity;
    float c = std::clamp(glm::dot(n, v), 0.0f, 1.0f);
    return m.reflectivity + (1.0f - m.reflectivity) * std::pow(1.0f - c, 5.0f);
  }

  glm::vec3 bounce(const Hit& h, glm::vec3 direction, int depth, Path& path) const {
    if (depth <= 0)
      return scene_.environment.empty() ? glm::vec3(0.0f)
                                        : sampleEnvironment(scene_.environment, direction);
    return radiance({offset(h, direction), direction}, depth - 1, false, path);
  }

  glm::vec3 shade(const Ray& ray, const Hit& h, int depth, Path& path) const {
    const Material& m = *h.surface->material;
    glm::vec3 albedo = m.color;
    if (m.texture >= 0) albedo *= sampleTexture(scene_.textures[size_t(m.texture)], h.uv);
    glm::vec3 v = -ray.direction;
    if (m.shader == "diffuse") return diffuse(h, albedo, path);
    // Fur: darker toward the roots (fur.frag), the skin (shell 0) darkest.
    if (m.fur.shells > 0) albedo *= glm::mix(m.fur.rootShade, 1.0f, h.surface->height);
    glm::vec3 n = m.shader == "normalmap" ? mappedNormal(h, m) : h.n;
    glm::vec3 surface = phong(h, n, v, albedo, m, path);
    bool reflects = m.shader == "envmap" || (m.shader == "mirror" && m.planarMirror && h.front);
    if (!reflects) return surface;
    // What the rasterizer fakes: the whole scene, reflected and refracted, for real.
    if (m.shader == "envmap" && m.transmission > 0.0f) {
      float eta = h.front ? 1.0f / m.ior : m.ior;  // entering, or leaving the solid
      glm::vec3 t = glm::refract(ray.direction, n, eta);
      glm::vec3 through = glm::length(t) > 0.0f
                              ? bounce(h, glm::normalize(t), depth, path)
                              : bounce(h, glm::reflect(ray.direction, n), depth, path);
      surface = glm::mix(surface, through, m.transmission);
    }
    float f = reflectance(m, n, v);
    if (f <= 0.0f) return surface;
    glm::vec3 r = glm::reflect(ray.direction, n);
    if (m.glossiness > 0.0f) {
      glm::vec3 g = samplePhongLobe(r, m.glossiness, path.rng);
      if (glm::dot(g, n) > 0.0f) r = g;  // below the surface: keep the mirror direction
    }
    return glm::mix(surface, bounce(h, r, depth, path), f);
  }

  const Scene& scene_;
  const World& world_;
  const TraceDesc& desc_;
  std::vector<PointLight> lights_;
};

}  // namespace

Result<TraceResult> traceScene(const Scene& scene, const TraceDesc& desc) {
  if (desc.width < 1 || desc.height < 1 || desc.width > 16384 || desc.height > 16384)
    return makeError("trace size {}x{}: each side must be 1 to 16384 pixels", desc.width,
                     desc.height);
  if (desc.spp < 1 || desc.spp > 65536) return makeError("--spp {}: expected 1 to 65536", desc.spp);
  auto start = std::chrono::steady_clock::now();
  World world;
  if (auto r = buildWorld(scene, world); !r) return r.error();
  Tracer tracer(scene, world, desc);

  const int w = desc.width, h = desc.height, tile = 16;
  const int tilesX = (w + tile - 1) / tile, tilesY = (h + tile - 1) / tile, tiles = tilesX * tilesY;
  glm::mat4 inverse =
      glm::inverse(scene.camera.projection(float(w) / float(h)) * scene.camera.view());
  TraceResult result{.linear = ImageF::create(w, h, 3)};
  std::atomic<int> next{0}, done{0};
  std::atomic<uint64_t> rays{0};
  int strata = std::max(1, int(std::sqrt(float(desc.spp))));
  auto work = [&] {
    uint64_t local = 0;
    for (int t; (t = next.fetch_add(1)) < tiles; done.fetch_add(1)) {
      int tx = t % tilesX, ty = t / tilesX;
      for (int y = ty * tile; y < std::min(h, (ty + 1) * tile); ++y)
        for (int x = tx * tile; x < std::min(w, (tx + 1) * tile); ++x) {
          Pcg32 rng(uint64_t(y) * uint64_t(w) + uint64_t(x));  // one stream per pixel
          glm::vec3 sum(0.0f);
          for (int s = 0; s < desc.spp; ++s) {
            // Stratified where spp is a square, jittered within each cell.
            float jx = (float(s % strata) + rng.nextFloat()) / float(strata);
            float jy = (float((s / strata) % strata) + rng.nextFloat()) / float(strata);
            glm::vec2 ndc((float(x) + jx) / float(w) * 2.0f - 1.0f,
                          1.0f - (float(y) + jy) / float(h) * 2.0f);
            glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f),
                      b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
            glm::vec3 origin = glm::vec3(a) / a.w;
            glm::vec3 dir = glm::normalize(glm::vec3(b) / b.w - origin);
            Path path{rng};
            sum += tracer.radiance({origin, dir}, desc.maxDepth, true, path);
            local += path.rays;
          }
          glm::vec3 c = sum / float(desc.spp);
          for (int k = 0; k < 3; ++k) result.linear.at(x, y)[k] = c[k];
        }
    }
    rays.fetch_add(local);
  };
  int threads =
      desc.threads > 0 ? desc.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back(work);
  while (desc.progress && done.load() < tiles) {
    desc.progress(float(done.load()) / float(tiles));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (std::thread& t : pool) t.join();
  if (desc.progress) desc.progress(1.0f);

  result.image = Image8::create(w, h, 3);
  for (size_t i = 0; i < result.linear.pixels.size(); ++i)
    result.image.pixels[i] = linearToSrgb8(result.linear.pixels[i]);
  result.rays = rays.load();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace shadelab
