// The reference tracer: camera rays over 16x16 tiles on every core, one PCG stream per pixel.
#include "trace/tracer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "base/color.h"
#include "base/pcg.h"
#include "trace/shading.h"

namespace shadelab {

namespace {

// One pixel's samples: stratified where spp is a square, jittered within each cell, one PCG
// stream per pixel (the same image for any thread count). `rays` counts what it cast.
glm::vec3 tracePixel(const Shader& shader, const TraceDesc& desc, const glm::mat4& inverse, int x,
                     int y, uint64_t& rays) {
  const int w = desc.width, h = desc.height;
  int strata = std::max(1, int(std::sqrt(float(desc.spp))));
  Pcg32 rng(uint64_t(y) * uint64_t(w) + uint64_t(x));
  glm::vec3 sum(0.0f);
  if (desc.centres) {
    Path path{rng};
    glm::vec2 ndc((float(x) + 0.5f) / float(w) * 2.0f - 1.0f,
                  1.0f - (float(y) + 0.5f) / float(h) * 2.0f);
    sum = shader.radiance(cameraRay(inverse, ndc), desc.maxDepth, true, path);
    rays += path.rays;
    return sum;
  }
  for (int s = 0; s < desc.spp; ++s) {
    float jx = (float(s % strata) + rng.nextFloat()) / float(strata);
    float jy = (float((s / strata) % strata) + rng.nextFloat()) / float(strata);
    glm::vec2 ndc((float(x) + jx) / float(w) * 2.0f - 1.0f,
                  1.0f - (float(y) + jy) / float(h) * 2.0f);
    Path path{rng};
    sum += shader.radiance(cameraRay(inverse, ndc), desc.maxDepth, true, path);
    rays += path.rays;
  }
  return sum / float(desc.spp);
}

}  // namespace

Result<TraceResult> traceScene(const Scene& scene, const TraceDesc& desc) {
  if (desc.width < 1 || desc.height < 1 || desc.width > 16384 || desc.height > 16384)
    return makeError("trace size {}x{}: each side must be 1 to 16384 pixels", desc.width,
                     desc.height);
  if (desc.spp < 1 || desc.spp > 65536) return makeError("--spp {}: expected 1 to 65536", desc.spp);
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    if (m.technique == Technique::Custom && m.traceAs == Technique::Custom)
      return makeError(
          "material {} ({}): the tracer cannot run a custom shader; name the built-in model it "
          "stands for (\"trace_as\": \"phong\", ...)",
          i, m.fragmentShader);
  }
  auto start = std::chrono::steady_clock::now();
  World world;
  if (auto r = world.build(scene); !r) return r.error();
  Shader shader(scene, world);

  const int w = desc.width, h = desc.height, tile = 16;
  const int tilesX = (w + tile - 1) / tile, tilesY = (h + tile - 1) / tile, tiles = tilesX * tilesY;
  glm::mat4 inverse =
      glm::inverse(scene.camera.projection(float(w) / float(h)) * scene.camera.view());
  TraceResult result{.linear = ImageF::create(w, h, 3)};
  std::atomic<int> next{0}, done{0};
  std::atomic<uint64_t> rays{0};
  auto work = [&] {
    uint64_t local = 0;
    for (int t; (t = next.fetch_add(1)) < tiles; done.fetch_add(1)) {
      int tx = t % tilesX, ty = t / tilesX;
      for (int y = ty * tile; y < std::min(h, (ty + 1) * tile); ++y)
        for (int x = tx * tile; x < std::min(w, (tx + 1) * tile); ++x) {
          glm::vec3 c = tracePixel(shader, desc, inverse, x, y, local);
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
