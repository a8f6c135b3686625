// The reference tracer: 16x16 tiles on every core, camera rays in packets of 4x4 pixels, one PCG
// stream per pixel.
#include "trace/tracer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "base/color.h"
#include "base/pcg.h"
#include "trace/record_queue.h"
#include "trace/shading.h"

namespace shadelab {

namespace {

constexpr int kBlock = 4;  // a packet's pixels: kBlock x kBlock
static_assert(kBlock * kBlock == World::kPacket);

template <size_t... I>
std::array<Path, sizeof...(I)> pathsOver(Pcg32* rngs, std::index_sequence<I...>) {
  return {Path{rngs[I]}...};
}

// Below the window's threads: the scheduler gives them the cores first (Linux: a thread's nice
// value is its own). Nice 19: measured against 10 (the raster's frames 1.9x slower beside it)
// and SCHED_IDLE (the first picture late), README's Results.
void lowerThreadPriority() {
#ifdef __linux__
  setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)), 19);
#endif
}

struct Counts {
  uint64_t rays = 0, shadow = 0;
};

// What every block of a trace shares; `spread`: the angle a sample's footprint spans.
struct BlockContext {
  const Shader& shader;
  const TraceDesc& desc;
  const glm::mat4& inverse;
  float spread;
};

// One sample set of the block's lanes (desc.spp camera rays a pixel), summed into `sums`.
void sampleLanes(const BlockContext& b, int x0, int y0, const bool* active, Pcg32* rngs,
                 Path* const* lanes, glm::vec3* sums) {
  constexpr int kN = World::kPacket;
  const TraceDesc& desc = b.desc;
  const int w = desc.width, h = desc.height;
  const int strata = std::max(1, int(std::sqrt(float(desc.spp))));
  const int samples = desc.centres ? 1 : desc.spp;
  for (int s = 0; s < samples; ++s) {
    Ray rays[kN];
    for (int i = 0; i < kN; ++i) {
      if (!active[i]) continue;
      float jx = 0.5f, jy = 0.5f;
      if (!desc.centres) {
        jx = (float(s % strata) + rngs[i].nextFloat()) / float(strata);
        jy = (float((s / strata) % strata) + rngs[i].nextFloat()) / float(strata);
      }
      glm::vec2 ndc((float(x0 + i % kBlock) + jx) / float(w) * 2.0f - 1.0f,
                    1.0f - (float(y0 + i / kBlock) + jy) / float(h) * 2.0f);
      rays[i] = cameraRay(b.inverse, ndc);
    }
    glm::vec3 values[kN];
    b.shader.radiance16(active, rays, desc.maxDepth, lanes, values);
    for (int i = 0; i < kN; ++i)
      if (active[i]) sums[i] += values[i];
  }
}

// The samples of a block of kBlock x kBlock pixels from (x0, y0), a packet of camera rays per
// sample: stratified where spp is a square, jittered within each cell, one PCG stream per pixel
// and sequence drawn in the order one pixel at a time would draw it (the same image for any
// thread count and packet size). `records`: where the hits of materials with shaders of their
// own go (null: none has one).
void traceBlock(const BlockContext& b, int x0, int y0, ImageF& out, Counts& counts,
                RecordSink* records) {
  constexpr int kN = World::kPacket;
  const TraceDesc& desc = b.desc;
  const int w = desc.width, h = desc.height;
  const int samples = desc.centres ? 1 : desc.spp;
  bool active[kN];
  Pcg32 rngs[kN];
  const auto& r = desc.region;
  for (int i = 0; i < kN; ++i) {
    int x = x0 + i % kBlock, y = y0 + i / kBlock;
    active[i] = x < w && y < h &&
                (r.width == 0 || (x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height));
  }
  std::array<Path, kN> paths = pathsOver(rngs, std::make_index_sequence<kN>());
  Path* lanes[kN];
  for (int i = 0; i < kN; ++i) {
    lanes[i] = &paths[size_t(i)];
    lanes[i]->records = records;
    lanes[i]->pixel = uint32_t((y0 + i / kBlock) * w + x0 + i % kBlock);
    lanes[i]->weight = glm::vec3(1.0f / float(samples));
    lanes[i]->spread = b.spread;
  }
  for (int q = 0; q < std::max(1, desc.sequences); ++q) {
    // Sequence n's seeds follow sequence n - 1's: every pixel of every pass its own stream.
    uint64_t sequence = desc.sequence + uint64_t(q);
    for (int i = 0; i < kN; ++i)
      rngs[i] = Pcg32((sequence * uint64_t(h) + uint64_t(y0 + i / kBlock)) * uint64_t(w) +
                      uint64_t(x0 + i % kBlock));
    glm::vec3 sums[kN] = {};
    sampleLanes(b, x0, y0, active, rngs, lanes, sums);
    for (int i = 0; i < kN; ++i) {
      if (!active[i]) continue;
      glm::vec3 c = desc.centres ? sums[i] : sums[i] / float(desc.spp);
      size_t at = size_t(lanes[i]->pixel) * 3;
      if (desc.sum)
        for (int k = 0; k < 3; ++k) desc.sum[at + size_t(k)] += double(c[k]);
      else
        for (int k = 0; k < 3; ++k) out.pixels[at + size_t(k)] = c[k];
    }
  }
  for (int i = 0; i < kN; ++i) {
    if (!active[i]) continue;
    counts.rays += paths[size_t(i)].rays;
    counts.shadow += paths[size_t(i)].shadowRays;
  }
}

Result<void> checkTraceDesc(const TraceDesc& desc) {
  if (desc.width < 1 || desc.height < 1 || desc.width > 16384 || desc.height > 16384)
    return makeError("trace size {}x{}: each side must be 1 to 16384 pixels", desc.width,
                     desc.height);
  if (desc.spp < 1 || desc.spp > 65536) return makeError("--spp {}: expected 1 to 65536", desc.spp);
  if (desc.sequences < 1 || desc.sequences > 65536 || (desc.sequences > 1 && !desc.sum))
    return makeError("trace of {} sequences: expected 1 to 65536, more than one into a sum",
                     desc.sequences);
  const auto& r = desc.region;
  if (r.width != 0 && (r.width < 0 || r.height < 1 || r.x < 0 || r.y < 0 ||
                       r.x + r.width > desc.width || r.y + r.height > desc.height))
    return makeError("trace region {},{} {}x{}: expected a rectangle inside the {}x{} picture", r.x,
                     r.y, r.width, r.height, desc.width, desc.height);
  return {};
}

}  // namespace

struct Tracer::Impl {
  explicit Impl(const Scene& s) : scene(&s) {}
  const Scene* scene;
  World world;
  std::optional<Shader> shader;
  std::mutex poolMutex;
  std::vector<RecordSink> pool;  // the last trace's record sinks, for the next one's
};

Tracer::~Tracer() = default;

const World& Tracer::world() const {
  return impl_->world;
}

Result<std::unique_ptr<Tracer>> Tracer::create(const Scene& scene, Intersector with) {
  std::unique_ptr<Tracer> tracer(new Tracer);
  tracer->impl_ = std::make_unique<Impl>(scene);
  if (auto r = tracer->impl_->world.build(scene, with); !r) return r.error();
  tracer->impl_->shader.emplace(scene, tracer->impl_->world);
  return tracer;
}

bool Tracer::rebind(const Scene& scene) {
  if (!impl_->world.rebind(scene)) return false;
  impl_->scene = &scene;
  impl_->shader.emplace(scene, impl_->world);
  return true;
}

// The picture encoded where traced (outside a region it stays 0, as its linear values do),
// and the camera rays cast.
static void encodeTraced(const TraceDesc& desc, TraceResult& result, bool encoded) {
  const int w = desc.width, h = desc.height;
  const bool region = desc.region.width != 0;
  const size_t from = region ? size_t(desc.region.y) * size_t(w) * 3 : 0;
  const size_t to = region ? size_t(desc.region.y + desc.region.height) * size_t(w) * 3
                           : result.linear.pixels.size();
  if (!encoded && desc.encode)  // else each worker encoded its tiles
    for (size_t i = from; i < to; ++i)
      result.image.pixels[i] = linearToSrgb8(result.linear.pixels[i]);
  uint64_t pixels = desc.region.width != 0
                        ? uint64_t(desc.region.width) * uint64_t(desc.region.height)
                        : uint64_t(w) * uint64_t(h);
  result.cameraRays =
      pixels * uint64_t(desc.centres ? 1 : desc.spp) * uint64_t(std::max(1, desc.sequences));
}

// Which materials desc.shader shades (by index), or why the scene cannot be traced: a custom
// material that it does not shade and no technique stands for.
static Result<std::vector<char>> recordedMaterials(const Scene& scene, const TraceDesc& desc) {
  std::vector<char> takes(scene.materials.size(), 0);
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    takes[i] = desc.shader && desc.shader->shades(int(i));
    if (m.technique != Technique::Custom || takes[i] || m.traceAs != Technique::Custom) continue;
    return makeError(
        "material {} ({}): the tracer runs a shader on the surface entry point "
        "(common/entry.glsl) on its hits; this one has its own main(){}: name the built-in model "
        "it stands for (\"trace_as\": \"phong\", ...)",
        i, m.fragmentShader, desc.shader ? "" : " (or this trace has no GL to run shaders with)");
  }
  return takes;
}

// The angle between neighbouring samples' rays at the picture's centre: a sample's footprint.
static float sampleSpread(const glm::mat4& inverse, const TraceDesc& desc) {
  if (desc.levelZero) return 0.0f;
  Ray a = cameraRay(inverse, glm::vec2(0.0f)),
      b = cameraRay(inverse, {0.0f, 2.0f / float(desc.height)});
  float angle = std::acos(std::clamp(glm::dot(a.direction, b.direction), -1.0f, 1.0f));
  return desc.centres ? angle : angle / std::sqrt(float(desc.spp));
}

struct Tracer::Run {
  const TraceDesc& desc;
  BlockContext block;
  ImageF& out;
  Image8& image;       // encoded tile by tile as traced, where there are no records
  RecordQueue* queue;  // null: no records
  int tilesX, tiles;
  std::atomic<int> next{0}, done{0}, working{0};
  std::atomic<uint64_t> rays{0}, shadowRays{0};
  bool cancelled() const {
    return (desc.cancel && desc.cancel->load(std::memory_order_relaxed)) ||
           (queue && queue->failed());
  }
  void work(const std::vector<char>* takes);
  void encodeTile(int tx, int ty);
};

void Tracer::Run::encodeTile(int tx, int ty) {
  constexpr int tile = 16;
  const int w = desc.width, h = desc.height;
  for (int y = ty * tile; y < std::min(h, (ty + 1) * tile); ++y) {
    size_t from = (size_t(y) * size_t(w) + size_t(tx * tile)) * 3;
    size_t to = (size_t(y) * size_t(w) + size_t(std::min(w, (tx + 1) * tile))) * 3;
    for (size_t i = from; i < to; ++i) image.pixels[i] = linearToSrgb8(out.pixels[i]);
  }
}

void Tracer::Run::work(const std::vector<char>* takes) {
  constexpr int tile = 16;
  const int w = desc.width, h = desc.height;
  if (desc.background) lowerThreadPriority();
  Counts local;
  RecordSink records = queue ? queue->sink() : RecordSink(takes, 0);
  const auto& r = desc.region;
  auto stop = [this] { return cancelled(); };
  for (int t; !cancelled() && (t = next.fetch_add(1)) < tiles; done.fetch_add(1)) {
    int tx = t % tilesX, ty = t / tilesX;
    if (r.width != 0 && ((tx + 1) * tile <= r.x || tx * tile >= r.x + r.width ||
                         (ty + 1) * tile <= r.y || ty * tile >= r.y + r.height))
      continue;  // outside the region
    for (int y = ty * tile; y < std::min(h, (ty + 1) * tile); y += kBlock)
      for (int x = tx * tile; x < std::min(w, (tx + 1) * tile); x += kBlock)
        traceBlock(block, x, y, out, local, queue ? &records : nullptr);
    if (queue && records.size() > 0) queue->push(records, stop);
    if (!queue && desc.encode) encodeTile(tx, ty);  // with records, once they are all in
  }
  rays.fetch_add(local.rays);
  shadowRays.fetch_add(local.shadow);
  if (queue) queue->giveBack(std::move(records));
  working.fetch_sub(1);
  if (queue) queue->wake();
}

Result<TraceResult> Tracer::trace(const TraceDesc& desc) const {
  if (auto r = checkTraceDesc(desc); !r) return r.error();
  auto takes = recordedMaterials(*impl_->scene, desc);
  if (!takes) return takes.error();
  auto start = std::chrono::steady_clock::now();
  const Scene& scene = *impl_->scene;
  const int w = desc.width, h = desc.height, tile = 16;
  glm::mat4 inverse =
      glm::inverse(scene.camera.projection(float(w) / float(h)) * scene.camera.view());
  TraceResult result{.linear = ImageF::create(w, h, 3)};
  if (desc.encode) result.image = Image8::create(w, h, 3);
  int threads =
      desc.threads > 0 ? desc.threads : int(std::max(1u, std::thread::hardware_concurrency()));
#ifdef __EMSCRIPTEN__
  const bool inlined = true;  // on this thread: the page's module is built without threads
#else
  const bool inlined = threads == 1 && !desc.progress && !desc.background;
#endif
  bool anyRecorded = std::find(takes->begin(), takes->end(), 1) != takes->end();
  if (anyRecorded && desc.sum) return makeError("a trace with records is one sequence, written");
  std::optional<RecordQueue> queue;
  if (anyRecorded) {
    std::lock_guard lock(impl_->poolMutex);  // another trace of this tracer's at once gets none
    queue.emplace(scene, *desc.shader, result.linear, inlined, &*takes, impl_->shader->lightCount(),
                  std::move(impl_->pool));
    impl_->pool.clear();
  }
  const int tilesX = (w + tile - 1) / tile, tiles = tilesX * ((h + tile - 1) / tile);
  Run run{.desc = desc,
          .block = {*impl_->shader, desc, inverse, sampleSpread(inverse, desc)},
          .out = result.linear,
          .image = result.image,
          .queue = queue ? &*queue : nullptr,
          .tilesX = tilesX,
          .tiles = tiles};
  run.working = inlined ? 1 : threads;
  std::vector<std::thread> pool;
  if (inlined)
    run.work(&*takes);
  else
    for (int i = 0; i < threads; ++i) pool.emplace_back([&] { run.work(&*takes); });
  Result<void> shaded = serveRun(run, queue ? &*queue : nullptr);
  for (std::thread& t : pool) t.join();
  if (queue) {
    std::lock_guard lock(impl_->poolMutex);
    impl_->pool = queue->release();
  }
  if (!shaded) return shaded.error();
  if (run.cancelled()) return makeError("cancelled");
  if (desc.progress) desc.progress(1.0f);

  encodeTraced(desc, result, !queue);
  result.rays = run.rays.load();
  result.shadowRays = run.shadowRays.load();
  if (queue) result.records = queue->stats();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// While the workers trace: the progress reported, and the records shaded as they come.
Result<void> Tracer::serveRun(Run& run, RecordQueue* queue) {
  const TraceDesc& desc = run.desc;
  auto tick = [&] {
    if (desc.progress && !run.cancelled()) desc.progress(float(run.done.load()) / float(run.tiles));
  };
  if (queue) return queue->serve([&] { return run.working.load() == 0; }, tick);
  while (desc.progress && run.working.load() > 0 && !run.cancelled()) {
    tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return {};
}

Result<TraceResult> traceScene(const Scene& scene, const TraceDesc& desc) {
  auto start = std::chrono::steady_clock::now();
  if (auto r = checkTraceDesc(desc); !r) return r.error();
  auto tracer = Tracer::create(scene);
  if (!tracer) return tracer.error();
  auto result = (*tracer)->trace(desc);
  if (result)
    result->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace shadelab
