// `shadelab bench trace`: the reference tracer's rays per second, per scene (Embree's hits, or
// the lab's BVH), the median of several runs.
#include <chrono>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.h"
#include "app/bench_report.h"
#include "base/timing.h"
#include "builtin/scene_spec.h"
#include "trace/tracer.h"

namespace shadelab {

namespace {

// One scene's traces: timed, then its row printed (or its JSON kept in `out`).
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
  std::vector<double> seconds;
  TraceResult last;
  for (int run = 0; run < o.runs; ++run) {
    auto traced =
        (*tracer)->trace({.width = size.x, .height = size.y, .spp = o.spp, .threads = o.threads});
    if (!traced) return makeError("{}: {}", spec.name, traced.error().message);
    seconds.push_back(traced->seconds);
    last = std::move(*traced);
  }
  double t = summarize(seconds).median;
  auto perSecond = [&](uint64_t n) { return double(n) / t * 1e-6; };
  uint64_t bounce = last.rays - last.cameraRays - last.shadowRays;
  if (o.json) {
    out.push_back({{"scene", spec.name},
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
                   {"rays_per_s", double(last.rays) / t},
                   {"camera_rays_per_s", double(last.cameraRays) / t},
                   {"shadow_rays_per_s", double(last.shadowRays) / t}});
  } else {
    fmt::print("{:<12} {:>9.1f} {:>9.3f} {:>12.2f} {:>14.2f} {:>14.2f} {:>14.2f}\n", spec.name,
               setupMs, t, perSecond(last.rays), perSecond(last.cameraRays),
               perSecond(last.shadowRays), perSecond(bounce));
  }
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
  nlohmann::json out = nlohmann::json::array();
  if (!o.json)
    fmt::print("{:<12} {:>9} {:>9} {:>12} {:>14} {:>14} {:>14}\n", "scene", "setup ms", "trace s",
               "M rays/s", "M camera/s", "M shadow/s", "M bounce/s");
  for (const auto& spec : *scenes)
    if (auto r = benchTraceScene(*spec, o, *size, out); !r) return r;
  if (o.json) fmt::print("{}\n", out.dump(2));
  return {};
}

}  // namespace

int runBenchTrace(const BenchTraceOptions& options) {
  return exitCode(benchTrace(options));
}

}  // namespace shadelab
