// `shadelab bench trace`: the reference tracer's rays per second, per scene (Embree's hits, or
// the lab's BVH), the median of several runs.
#include <chrono>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.h"
#include "app/bench_report.h"
#include "base/timing.h"
#include "builtin/scene_spec.h"
#include "explain/shaded_trace.h"
#include "trace/progressive.h"
#include "trace/tracer.h"

namespace shadelab {

namespace {

struct Timed {
  double seconds = 0.0;  // the median run's
  TraceResult last;
};

Result<Timed> timeTraces(const Tracer& tracer, const TraceDesc& desc, int runs) {
  std::vector<double> seconds;
  Timed timed;
  for (int run = 0; run < runs; ++run) {
    auto traced = tracer.trace(desc);
    if (!traced) return traced.error();
    seconds.push_back(traced->seconds);
    timed.last = std::move(*traced);
  }
  timed.seconds = summarize(seconds).median;
  return timed;
}

// One row: a scene's rays per second by kind (or its JSON kept in `out`).
void reportTraces(const std::string& name, const BenchTraceOptions& o, glm::ivec2 size,
                  const Scene& scene, double setupMs, const Timed& timed, nlohmann::json& out) {
  const TraceResult& last = timed.last;
  double t = timed.seconds;
  auto perSecond = [&](uint64_t n) { return double(n) / t * 1e-6; };
  uint64_t bounce = last.rays - last.cameraRays - last.shadowRays;
  if (!o.json) {
    fmt::print("{:<18} {:>9.1f} {:>9.3f} {:>12.2f} {:>14.2f} {:>14.2f} {:>14.2f}\n", name, setupMs,
               t, perSecond(last.rays), perSecond(last.cameraRays), perSecond(last.shadowRays),
               perSecond(bounce));
    return;
  }
  out.push_back({{"scene", name},
                 {"width", size.x},
                 {"height", size.y},
                 {"spp", o.spp},
                 {"shadows", scene.shadows},
                 {"intersector", o.bvh ? "bvh" : "embree"},
                 {"setup_ms", setupMs},
                 {"trace_s", t},
                 {"rays", last.rays},
                 {"camera_rays", last.cameraRays},
                 {"shadow_rays", last.shadowRays},
                 {"bounce_rays", bounce},
                 {"shaded_hits", last.records.records},
                 {"shading_s", last.records.seconds},
                 {"rays_per_s", double(last.rays) / t},
                 {"camera_rays_per_s", double(last.cameraRays) / t},
                 {"shadow_rays_per_s", double(last.shadowRays) / t}});
}

// The live reference on the same view (the viewer's, without a window): its passes for
// --live-seconds, its rays per second over them beside the trace's.
Result<void> benchLive(const std::string& name, const BenchTraceOptions& o, glm::ivec2 size,
                       const Scene& scene, const Timed& traced, nlohmann::json& out) {
  ProgressiveTrace live(4096, o.threads, referenceShading(o.shaderDir));
  live.restart(scene, size, true);
  auto until = Clock::now() + std::chrono::duration<double>(o.liveSeconds);
  std::shared_ptr<const ReferenceFrame> last;
  while (Clock::now() < until) {
    if (auto f = live.newest(last ? last->view : 0, last ? last->spp : 0)) last = std::move(f);
    if (!live.error().empty()) return makeError("{} (live): {}", name, live.error());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!last) return makeError("{} (live): no picture in {} s", name, o.liveSeconds);
  double trace = double(traced.last.rays) / traced.seconds;
  if (o.json) {
    out.push_back({{"scene", name + " live"},
                   {"spp", last->spp},
                   {"rays_per_s", last->raysPerSecond},
                   {"of_trace", last->raysPerSecond / trace}});
    return {};
  }
  fmt::print(
      "{:<18} the live reference: {} spp in {:.1f} s, {:.2f} M rays/s, {:.0f} % of the "
      "trace's\n",
      name + " live", last->spp, o.liveSeconds, last->raysPerSecond * 1e-6,
      100.0 * last->raysPerSecond / trace);
  return {};
}

// One scene's traces: timed, then its row printed; with --custom again with its brdfs' GLSL on
// the tracer's hits, and the ratio of the two.
Result<void> benchTraceScene(const SceneSpec& spec, const BenchTraceOptions& o, glm::ivec2 size,
                             nlohmann::json& out) {
  auto built = buildSceneWithSets(spec, o.sets, o.time, true);
  if (!built) return built.error();
  Scene& scene = built->scene;
  if (o.shadows) scene.shadows = true;
  auto start = Clock::now();
  auto tracer = Tracer::create(scene, o.bvh ? Intersector::Bvh : Intersector::Embree);
  if (!tracer) return makeError("{}: {}", spec.name, tracer.error().message);
  double setupMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  TraceDesc desc{.width = size.x, .height = size.y, .spp = o.spp, .threads = o.threads};
  std::unique_ptr<TraceShading> shading;
  {  // a scene file's own shaders, where it has any
    auto s = TraceShading::create(scene, o.shaderDir);
    if (!s) return makeError("{}: {}", spec.name, s.error().message);
    shading = std::move(*s);
    desc.shader = shading->shader();
  }
  auto timed = timeTraces(**tracer, desc, o.runs);
  if (!timed) return makeError("{}: {}", spec.name, timed.error().message);
  reportTraces(spec.name, o, size, scene, setupMs, *timed, out);
  if (o.live)
    if (auto r = benchLive(spec.name, o, size, scene, *timed, out); !r) return r;
  if (!o.custom || desc.shader) return {};
  start = Clock::now();
  auto glsl = TraceShading::create(scene, o.shaderDir, true);
  if (!glsl) return makeError("{}: {}", spec.name, glsl.error().message);
  double glslSetupMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  desc.shader = (*glsl)->shader();
  auto custom = timeTraces(**tracer, desc, o.runs);
  if (!custom) return makeError("{}: {}", spec.name, custom.error().message);
  reportTraces(spec.name + " glsl", o, size, scene, glslSetupMs, *custom, out);
  if (!o.json)
    fmt::print(
        "{:<18} the brdfs' GLSL on the hits: {:.2f}x the C++ path's rays/s ({} hits, "
        "{:.3f} s of it in the GPU driver)\n",
        "",
        (double(custom->last.rays) / custom->seconds) / (double(timed->last.rays) / timed->seconds),
        custom->last.records.records, custom->last.records.seconds);
  return {};
}

// `bench trace`: each scene traced `runs` times (Embree's scene, or with --bvh the lab's BVH,
// built once, apart), medians:
// every ray, camera rays and shadow rays per second, each count over the trace's wall time.
Result<void> benchTrace(const BenchTraceOptions& o) {
  auto size = parseSize(o.size);
  if (!size) return size.error();
  if (o.runs < 1 || o.runs > 100) return makeError("--runs {}: expected 1 to 100", o.runs);
  if (o.spp < 1 || o.spp > 65536) return makeError("--spp {}: expected 1 to 65536", o.spp);
  auto scenes = chooseScenes(o.scenes);
  if (!scenes) return scenes.error();
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  BenchTraceOptions withDir = o;
  withDir.shaderDir = *shaderDir;
  nlohmann::json out = nlohmann::json::array();
  if (!o.json)
    fmt::print("{:<18} {:>9} {:>9} {:>12} {:>14} {:>14} {:>14}\n", "scene", "setup ms", "trace s",
               "M rays/s", "M camera/s", "M shadow/s", "M bounce/s");
  for (const auto& spec : *scenes)
    if (auto r = benchTraceScene(*spec, withDir, *size, out); !r) return r;
  if (o.json) fmt::print("{}\n", out.dump(2));
  return {};
}

}  // namespace

int runBenchTrace(const BenchTraceOptions& options) {
  return exitCode(benchTrace(options));
}

}  // namespace shadelab
