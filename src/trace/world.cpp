// The tracer's world: meshes and fur shells flattened into world space, and Embree's queries.
#include "trace/world.h"

#ifdef SHADELAB_EMBREE
#include <embree3/rtcore.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "base/color.h"

namespace shadelab {

namespace {

const Material kDefault{};

// A fur shell lets rays through where no strand reaches its height (fur.frag's discard).
bool strandThere(const Surface& s, unsigned prim, float u, float v) {
  const uint32_t* idx = &s.mesh.indices[size_t(prim) * 3];
  glm::vec2 uv =
      (1.0f - u - v) * s.mesh.uvs[idx[0]] + u * s.mesh.uvs[idx[1]] + v * s.mesh.uvs[idx[2]];
  return sampleTexture(*s.strands, uv * s.material->fur.strandScale, true).x > s.height;
}

#ifdef SHADELAB_EMBREE
void shellFilter(const RTCFilterFunctionNArguments* args) {
  const Surface& s = *static_cast<const Surface*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    float u = RTCHitN_u(args->hit, args->N, i), v = RTCHitN_v(args->hit, args->N, i);
    if (!strandThere(s, prim, u, v)) args->valid[i] = 0;
  }
}
#endif

// Every drawn node's mesh in world space; a furry node adds its shells (fur.vert's geometry:
// pushed out along the normal, posed i / lagShells steps back, the tips bent by gravity).
std::vector<Surface> collectSurfaces(const Scene& scene) {
  std::vector<Surface> out;
  traverse(scene.root, [&](const Node& node, const glm::mat4& world) {
    if (node.mesh < 0) return;
    const Material* m = node.material >= 0 ? &scene.materials[size_t(node.material)] : &kDefault;
    const Mesh& mesh = scene.meshes[size_t(node.mesh)];
    out.push_back({.material = m, .materialIndex = node.material, .node = node.name, .mesh = mesh});
    transformMesh(out.back().mesh, world);
    const Fur& fur = m->fur;
    if (m->technique != Technique::Fur || fur.shells <= 1 || fur.strands < 0) return;
    auto past = scene.pastWorlds.find(node.name);
    for (int shell = 1; shell < fur.shells; ++shell) {
      size_t k = size_t(std::min(shell / std::max(1, fur.lagShells), kFurHistory - 1));
      glm::mat4 pose = world;
      if (past != scene.pastWorlds.end() && !past->second.empty())
        pose = past->second[std::min(k, past->second.size() - 1)];
      Surface s{.material = m,
                .materialIndex = node.material,
                .node = node.name,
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

}  // namespace

World::~World() {
#ifdef SHADELAB_EMBREE
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
#endif
}

bool World::hasEmbree() {
#ifdef SHADELAB_EMBREE
  return true;
#else
  return false;
#endif
}

#ifdef SHADELAB_EMBREE
// A surface's triangles as an Embree geometry; a fur shell's filtered to its strands.
static RTCGeometry embreeGeometry(RTCDevice device, Surface& s) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), s.mesh.vertexCount()));
  for (size_t i = 0; i < s.mesh.vertexCount(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + size_t(k)] = s.mesh.positions[i][k];
  auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), s.mesh.triangleCount()));
  std::copy(s.mesh.indices.begin(), s.mesh.indices.end(), idx);
  if (s.shell > 0) {
    rtcSetGeometryUserData(g, &s);
    rtcSetGeometryIntersectFilterFunction(g, shellFilter);
    rtcSetGeometryOccludedFilterFunction(g, shellFilter);
  }
  return g;
}
#endif

Result<void> World::build(const Scene& scene, Intersector with) {
  if (with == Intersector::Default) with = hasEmbree() ? Intersector::Embree : Intersector::Bvh;
  with_ = with;
  surfaces_ = collectSurfaces(scene);
  Bounds all{glm::vec3(1e30f), glm::vec3(-1e30f)};
  for (const Surface& s : surfaces_) {
    if (s.mesh.triangleCount() == 0) continue;
    Bounds b = computeBounds(s.mesh);
    all.min = glm::min(all.min, b.min);
    all.max = glm::max(all.max, b.max);
  }
  if (all.max.x >= all.min.x) {
    extent_ = std::max(glm::length(all.size()), 1.0f);
    epsilon_ = 1e-5f * extent_;
  }
  if (with == Intersector::Bvh) {
    std::vector<const Mesh*> meshes;
    std::vector<bool> shells;
    for (const Surface& s : surfaces_) {
      meshes.push_back(&s.mesh);
      shells.push_back(s.shell > 0);
    }
    bvh_.build(meshes, shells, [this](uint32_t geometry, uint32_t primitive, float u, float v) {
      return strandThere(surfaces_[geometry], primitive, u, v);
    });
    return {};
  }
#ifdef SHADELAB_EMBREE
  device_ = rtcNewDevice(nullptr);
  if (!device_)
    return makeError("Embree: cannot create a device (error {})", int(rtcGetDeviceError(nullptr)));
  scene_ = rtcNewScene(device_);
  for (size_t id = 0; id < surfaces_.size(); ++id) {
    Surface& s = surfaces_[id];
    if (s.mesh.triangleCount() == 0) continue;
    RTCGeometry g = embreeGeometry(device_, s);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(scene_, g, unsigned(id));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene_);
  if (rtcGetDeviceError(device_) != RTC_ERROR_NONE)
    return makeError("Embree: the scene could not be built (error {})",
                     int(rtcGetDeviceError(device_)));
  return {};
#else
  return makeError("this build has no Embree: the tracer's hits come from its BVH");
#endif
}

bool World::rebind(const Scene& scene) {
  std::vector<Surface> now = collectSurfaces(scene);
  if (now.size() != surfaces_.size()) return false;
  for (size_t i = 0; i < now.size(); ++i)
    if (now[i].mesh != surfaces_[i].mesh || now[i].shell != surfaces_[i].shell) return false;
  for (size_t i = 0; i < now.size(); ++i) {  // the materials, strands and names of `scene`
    Mesh mesh = std::move(surfaces_[i].mesh);
    surfaces_[i] = std::move(now[i]);
    surfaces_[i].mesh = std::move(mesh);  // the one Embree's buffers were copied from
  }
  return true;
}

bool World::intersect(const Ray& ray, Hit& h) const {
#ifdef SHADELAB_EMBREE
  if (with_ == Intersector::Embree) return intersectEmbree(ray, h);
#endif
  BvhHit b;
  if (!bvh_.intersect(ray.origin, ray.direction, INFINITY, b)) return false;
  fillHit(ray, b.geometry, b.primitive, b.u, b.v, b.ng, b.t, h);
  return true;
}

#ifdef SHADELAB_EMBREE
bool World::intersectEmbree(const Ray& ray, Hit& h) const {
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
  rtcIntersect1(scene_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  fillHit(ray, rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v,
          {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z}, rh.ray.tfar, h);
  return true;
}

#endif

void World::intersect16(const bool* active, const Ray* rays, Hit* hits, bool* found,
                        bool coherent) const {
  if (with_ == Intersector::Bvh) {
    for (int i = 0; i < kPacket; ++i)
      if (active[i]) found[i] = intersect(rays[i], hits[i]);
    return;
  }
#ifdef SHADELAB_EMBREE
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  if (coherent) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) int valid[kPacket];
  alignas(64) RTCRayHit16 rh;
  for (int i = 0; i < kPacket; ++i) {
    valid[i] = active[i] ? -1 : 0;
    const Ray& r = rays[i];
    rh.ray.org_x[i] = r.origin.x;
    rh.ray.org_y[i] = r.origin.y;
    rh.ray.org_z[i] = r.origin.z;
    rh.ray.dir_x[i] = r.direction.x;
    rh.ray.dir_y[i] = r.direction.y;
    rh.ray.dir_z[i] = r.direction.z;
    rh.ray.tnear[i] = 0.0f;
    rh.ray.tfar[i] = INFINITY;
    rh.ray.time[i] = 0.0f;
    rh.ray.mask[i] = 0xFFFFFFFF;
    rh.ray.id[i] = unsigned(i);
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, scene_, &context, &rh);
  for (int i = 0; i < kPacket; ++i) {
    if (!active[i]) continue;
    found[i] = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    if (found[i])
      fillHit(rays[i], rh.hit.geomID[i], rh.hit.primID[i], rh.hit.u[i], rh.hit.v[i],
              {rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]}, rh.ray.tfar[i], hits[i]);
  }
#else
  (void)coherent;
#endif
}

void World::fillHit(const Ray& ray, unsigned geomID, unsigned primID, float u, float v,
                    glm::vec3 ng, float t, Hit& h) const {
  const Surface& s = surfaces_[geomID];
  const uint32_t* i = &s.mesh.indices[size_t(primID) * 3];
  float w = 1.0f - u - v;
  h.surface = &s;
  h.t = t;
  h.p = ray.origin + ray.direction * h.t;
  h.n = glm::normalize(w * s.mesh.normals[i[0]] + u * s.mesh.normals[i[1]] +
                       v * s.mesh.normals[i[2]]);
  h.uv = w * s.mesh.uvs[i[0]] + u * s.mesh.uvs[i[1]] + v * s.mesh.uvs[i[2]];
  h.triangle = primID;
  h.tangent = glm::vec4(0.0f);
  if ((s.material->normalMap >= 0 || s.material->technique == Technique::Custom) &&
      !s.mesh.tangents.empty())
    h.tangent = w * s.mesh.tangents[i[0]] + u * s.mesh.tangents[i[1]] + v * s.mesh.tangents[i[2]];
  h.color = glm::vec4(1.0f);
  if (!s.mesh.colors.empty())
    h.color = w * s.mesh.colors[i[0]] + u * s.mesh.colors[i[1]] + v * s.mesh.colors[i[2]];
  h.geometric = glm::normalize(ng);
  h.front = glm::dot(h.geometric, ray.direction) < 0.0f;  // as gl_FrontFacing
  if (!h.front) {
    h.n = -h.n;
    h.geometric = -h.geometric;
  }
}

bool World::occluded(glm::vec3 from, glm::vec3 to) const {
  if (with_ == Intersector::Bvh) return bvh_.occluded(from, to - from, 1.0f - 1e-4f);
#ifdef SHADELAB_EMBREE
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
  rtcOccluded1(scene_, &context, &r);
  return r.tfar < 0.0f;
#else
  return false;  // not reached: a World without Embree has a BVH
#endif
}

void World::occluded16(const bool* active, const glm::vec3* from, const glm::vec3* to,
                       bool* blocked) const {
  if (with_ == Intersector::Bvh) {
    for (int i = 0; i < kPacket; ++i)
      if (active[i]) blocked[i] = occluded(from[i], to[i]);
    return;
  }
#ifdef SHADELAB_EMBREE
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // toward one light from one block
  alignas(64) int valid[kPacket];
  alignas(64) RTCRay16 r;
  for (int i = 0; i < kPacket; ++i) {
    valid[i] = active[i] ? -1 : 0;
    glm::vec3 d = to[i] - from[i];
    r.org_x[i] = from[i].x;
    r.org_y[i] = from[i].y;
    r.org_z[i] = from[i].z;
    r.dir_x[i] = d.x;
    r.dir_y[i] = d.y;
    r.dir_z[i] = d.z;
    r.tnear[i] = 0.0f;
    r.tfar[i] = 1.0f - 1e-4f;
    r.time[i] = 0.0f;
    r.mask[i] = 0xFFFFFFFF;
    r.id[i] = unsigned(i);
    r.flags[i] = 0;
  }
  rtcOccluded16(valid, scene_, &context, &r);
  for (int i = 0; i < kPacket; ++i)
    if (active[i]) blocked[i] = r.tfar[i] < 0.0f;
#endif
}

namespace {

// x wrapped into [0, size): one compare for the neighbours bilinear filtering asks for.
int wrap(int x, int size) {
  if (x >= 0 && x < size) return x;
  if (x == -1) return size - 1;
  if (x == size) return 0;
  return ((x % size) + size) % size;
}

}  // namespace

// Bilinear, repeating; sRGB textures decoded to linear as the GPU does.
glm::vec3 sampleTexture(const Texture& t, glm::vec2 uv, bool raw) {
  const Image8& im = t.image;
  if (t.nearest) {  // the texel the point falls in, as GL_NEAREST takes it
    glm::vec2 f = uv - glm::floor(uv);
    int x = std::min(int(f.x * float(im.width)), im.width - 1);
    int y = std::min(int(f.y * float(im.height)), im.height - 1);
    glm::vec3 c;
    for (int k = 0; k < 3; ++k) {
      uint8_t v = im.at(x, y)[std::min(k, im.channels - 1)];
      if (im.channels == 2 && k == 2) v = 0;
      c[k] = !raw && t.srgb ? srgb8ToLinear(v) : float(v) / 255.0f;
    }
    return c;
  }
  float fx = (uv.x - std::floor(uv.x)) * float(im.width) - 0.5f;
  float fy = (uv.y - std::floor(uv.y)) * float(im.height) - 0.5f;
  int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  float ax = fx - float(x0), ay = fy - float(y0);
  const bool decode = !raw && t.srgb;
  const int channels = im.channels;
  const std::array<float, 256>& srgb = srgb8Lookup();
  auto texel = [&](int x, int y) {
    const uint8_t* p = im.at(x, y);
    if (channels >= 3 && decode) return glm::vec3(srgb[p[0]], srgb[p[1]], srgb[p[2]]);
    glm::vec3 c;
    for (int k = 0; k < 3; ++k) {
      uint8_t v = p[std::min(k, channels - 1)];
      if (channels == 2 && k == 2) v = 0;  // RG maps have no blue
      c[k] = decode ? srgb[v] : float(v) / 255.0f;
    }
    return c;
  };
  int xa = wrap(x0, im.width), xb = wrap(x0 + 1, im.width);
  int ya = wrap(y0, im.height), yb = wrap(y0 + 1, im.height);
  return glm::mix(glm::mix(texel(xa, ya), texel(xb, ya), ax),
                  glm::mix(texel(xa, yb), texel(xb, yb), ax), ay);
}

}  // namespace shadelab
