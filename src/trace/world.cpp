// The tracer's world: meshes and fur shells flattened into world space, and Embree's queries.
#include "trace/world.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "base/color.h"

namespace shadelab {

namespace {

const Material kDefault{};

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
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

Result<void> World::build(const Scene& scene) {
  device_ = rtcNewDevice(nullptr);
  if (!device_)
    return makeError("Embree: cannot create a device (error {})", int(rtcGetDeviceError(nullptr)));
  scene_ = rtcNewScene(device_);
  surfaces_ = collectSurfaces(scene);
  Bounds all{glm::vec3(1e30f), glm::vec3(-1e30f)};
  for (size_t id = 0; id < surfaces_.size(); ++id) {
    Surface& s = surfaces_[id];
    if (s.mesh.triangleCount() == 0) continue;
    Bounds b = computeBounds(s.mesh);
    all.min = glm::min(all.min, b.min);
    all.max = glm::max(all.max, b.max);
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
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
    rtcAttachGeometryByID(scene_, g, unsigned(id));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene_);
  if (rtcGetDeviceError(device_) != RTC_ERROR_NONE)
    return makeError("Embree: the scene could not be built (error {})",
                     int(rtcGetDeviceError(device_)));
  if (all.max.x >= all.min.x) {
    extent_ = std::max(glm::length(all.size()), 1.0f);
    epsilon_ = 1e-5f * extent_;
  }
  return {};
}

bool World::intersect(const Ray& ray, Hit& h) const {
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
  const Surface& s = surfaces_[rh.hit.geomID];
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
  if (!s.mesh.colors.empty())
    h.color = w * s.mesh.colors[i[0]] + u * s.mesh.colors[i[1]] + v * s.mesh.colors[i[2]];
  h.geometric = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
  h.front = glm::dot(h.geometric, ray.direction) < 0.0f;  // as gl_FrontFacing
  if (!h.front) {
    h.n = -h.n;
    h.geometric = -h.geometric;
  }
  return true;
}

bool World::occluded(glm::vec3 from, glm::vec3 to) const {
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
}

Ray cameraRay(const glm::mat4& inverse, glm::vec2 ndc) {
  glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f), b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  glm::vec3 origin = glm::vec3(a) / a.w;
  return {origin, glm::normalize(glm::vec3(b) / b.w - origin)};
}

glm::vec3 World::offset(const Hit& h, glm::vec3 direction) const {
  return h.p + h.geometric * (glm::dot(direction, h.geometric) > 0.0f ? 1.0f : -1.0f) * epsilon_;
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

}  // namespace shadelab
