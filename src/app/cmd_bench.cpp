// `shadelab bench`: per scene, where the frame's time goes — first frame (upload and shader
// compilation), then frame times bounded by glFinish (median and spread), the time of the
// render() call itself, GPU timer queries, draw calls, triangles, samples that passed the depth
// test, peak memory.
#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.h"
#include "app/bench_report.h"
#include "base/timing.h"
#include "bench/lower_bound.h"
#include "bench/raw_reference.h"
#include "builtin/scene_spec.h"
#include "compare/metrics.h"
#include "gpu/context.h"
#include "gpu/query.h"
#include "raster/renderer.h"
#include "scenefile/scene_file.h"
#include "trace/tracer.h"

namespace shadelab {

namespace {

double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

// Frames of their own with a glFinish as each pass ends, so that on any driver a pass's time is
// its own work (a GPU would otherwise overlap them; the sum is a little over a plain frame's).
void timePasses(Renderer& renderer, const SceneSpec& spec, Scene& scene, Params& params,
                const BenchOptions& o, SceneFigures& f) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> times;
  std::vector<double> frames;
  Clock::time_point last;
  renderer.setPassObserver([&](const char* pass) {
    glFinish();
    if (!times.count(pass)) order.push_back(pass);
    times[pass].push_back(msSince(last));
    last = Clock::now();
  });
  for (int i = 0; i < o.frames; ++i) {
    poseScene(spec, scene, params, o.time + float(i) / 60.0f);
    auto t0 = Clock::now();
    last = t0;
    renderer.render(scene);
    frames.push_back(msSince(t0));
  }
  renderer.setPassObserver({});
  for (const std::string& pass : order) f.passes.emplace_back(pass, summarize(times[pass]).median);
  f.passFrameMs = summarize(frames).median;
}

Result<SceneFigures> benchScene(const SceneSpec& spec, const BenchOptions& o, glm::ivec2 size,
                                const std::string& shaderDir) {
  SceneFigures f{.name = spec.name};
  auto built = buildSceneWithSets(spec, o.sets, o.time, true);
  if (!built) return built.error();
  Params& params = built->params;
  Scene* scene = &built->scene;

  auto start = Clock::now();
  auto renderer =
      Renderer::create({.shaderDir = shaderDir, .width = size.x, .height = size.y, .msaa = o.msaa});
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(*scene); !r)
    return makeError("{}: {}", spec.name, r.error().message);
  renderer->render(*scene);
  glFinish();
  f.firstFrameMs = msSince(start);

  Query samplesQuery = Query::create(GL_SAMPLES_PASSED), timeQuery = Query::create(GL_TIME_ELAPSED);
  std::vector<double> frame, submit, cpu, gpu;
  for (int i = 0; i < o.frames; ++i) {
    poseScene(spec, *scene, params, o.time + float(i) / 60.0f);  // an animated frame
    auto t0 = Clock::now();
    double c0 = threadCpuMs();
    samplesQuery.begin();
    timeQuery.begin();
    renderer->render(*scene);
    timeQuery.end();
    samplesQuery.end();
    submit.push_back(msSince(t0));  // the render() call returns: what the CPU spent submitting
    glFinish();
    frame.push_back(msSince(t0));
    cpu.push_back(threadCpuMs() - c0);
    f.samplesPassed = samplesQuery.result();
    gpu.push_back(double(timeQuery.result()) * 1e-6);
  }
  f.frameMs = summarize(frame);
  f.submitMs = summarize(submit);
  f.cpuMs = summarize(cpu);
  f.gpuMs = summarize(gpu);
  f.stats = renderer->stats();
  if (o.passes) timePasses(*renderer, spec, *scene, params, o, f);
  f.peakMb = peakRssMb();
  return f;
}

// The framework and another program — the raw-GL reference (our pipeline without the
// framework) or the floor (the cheapest program we could write for the picture) — on the same
// static frame of a scene, frame by frame in turn (which goes first alternates), so drift in the
// machine's speed hits both alike. CPU: this thread's time per frame, so framework - other is
// what our code costs the CPU. The two must draw the same picture, or the ratio compares
// different work: beyond kVsOtherFlip the scene is reported and not compared.

// The other program for a scene, as two calls: draw a frame, read it back.
struct OtherProgram {
  std::function<void()> frame;
  std::function<Image8()> readback;
  std::shared_ptr<void> keep;  // owns the program
};
Result<std::optional<OtherProgram>> makeOther(Other kind, const Scene& scene, glm::ivec2 size,
                                              int msaa, const std::string& shaderDir) {
  auto wrap = [](auto program) {
    auto* p = program.get();
    std::shared_ptr<void> keep(std::move(program));
    return std::optional<OtherProgram>(OtherProgram{
        .frame = [p] { p->frame(); }, .readback = [p] { return p->readback(); }, .keep = keep});
  };
  if (kind == Other::Raw) {
    if (!rawUnsupported(scene).empty()) return std::optional<OtherProgram>();
    auto raw = RawReference::create(scene, size, msaa, shaderDir);
    if (!raw) return raw.error();
    return wrap(std::move(*raw));
  }
  if (!lowerBoundUnsupported(scene).empty()) return std::optional<OtherProgram>();
  auto floor = LowerBound::create(scene, size, msaa);
  if (!floor) return floor.error();
  return wrap(std::move(*floor));
}

Result<std::optional<VsOther>> vsOther(Other kind, const SceneSpec& spec, const BenchOptions& o,
                                       glm::ivec2 size, const std::string& shaderDir) {
  auto built = buildSceneWithSets(spec, o.sets, o.time, true);
  if (!built) return built.error();
  Scene* scene = &built->scene;
  auto other = makeOther(kind, *scene, size, o.msaa, shaderDir);
  if (!other) return other.error();
  if (!*other) {
    std::string why = kind == Other::Raw ? rawUnsupported(*scene) : lowerBoundUnsupported(*scene);
    return std::optional<VsOther>(VsOther{.scene = spec.name, .skipped = why});
  }
  auto renderer =
      Renderer::create({.shaderDir = shaderDir, .width = size.x, .height = size.y, .msaa = o.msaa});
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(*scene); !r) return r.error();
  std::vector<double> times[2], cpu[2];
  auto timed = [&](int which) {
    auto t0 = Clock::now();
    double c0 = threadCpuMs();
    if (which == 0)
      renderer->render(*scene);
    else
      (*other)->frame();
    glFinish();
    return std::pair{msSince(t0), threadCpuMs() - c0};
  };
  timed(0), timed(1);  // shader compilation
  auto flip = computeFlip(renderer->readback(), (*other)->readback());
  if (!flip) return flip.error();
  for (int f = 0; f < 2 * o.frames; ++f)
    for (int k = 0; k < 2; ++k) {
      int which = (f + k) % 2;
      auto [ms, cpuMs] = timed(which);
      times[which].push_back(ms);
      cpu[which].push_back(cpuMs);
    }
  return std::optional<VsOther>(VsOther{.scene = spec.name,
                                        .framework = summarize(times[0]).median,
                                        .other = summarize(times[1]).median,
                                        .frameworkCpu = summarize(cpu[0]).median,
                                        .otherCpu = summarize(cpu[1]).median,
                                        .flip = flip->mean});
}

// Each chosen scene's figures, printed as they come unless JSON.
Result<std::vector<SceneFigures>> benchScenes(
    const std::vector<std::shared_ptr<const SceneSpec>>& chosen, const BenchOptions& o,
    glm::ivec2 size, const std::string& shaderDir) {
  std::vector<SceneFigures> all;
  for (const auto& d : chosen) {
    auto f = benchScene(*d, o, size, shaderDir);
    if (!f) return f.error();
    if (!o.json) printSceneRow(*f), printPasses(*f);
    all.push_back(std::move(*f));
  }
  return all;
}

// Each chosen scene against its raw GL or floor program, printed as it comes unless JSON.
Result<std::vector<VsOther>> vsOthers(Other kind,
                                      const std::vector<std::shared_ptr<const SceneSpec>>& chosen,
                                      const BenchOptions& o, glm::ivec2 size,
                                      const std::string& shaderDir) {
  std::vector<VsOther> compared;
  if (kind == Other::Floor && !o.json) fmt::print("floor programs: {}\n", LowerBound::describe());
  for (const auto& d : chosen) {
    auto r = vsOther(kind, *d, o, size, shaderDir);
    if (!r) return r.error();
    if (!(*r)->skipped.empty()) {
      if (kind == Other::Floor && !o.json)
        fmt::print("{}: no floor program ({})\n", d->name, (*r)->skipped);
      continue;
    }
    compared.push_back(**r);
    if (!o.json) printVsOther(kind, compared.back());
  }
  return compared;
}

// The fur methods against each other, printed unless JSON.
Result<FurMethods> benchFurMethods(const BenchOptions& o, glm::ivec2 size,
                                   const std::string& shaderDir) {
  auto fur = furMethods(o, size, shaderDir, std::min(o.frames, 10));
  if (!fur) return fur.error();
  if (!o.json)
    fmt::print(
        "fur: as drawn (back-facing shells culled, shells after the resolve) {:.1f} ms, FLIP "
        "{:.4f} from the plain method; the shells multisampled {:.1f} ms, FLIP {:.4f}; plain "
        "(every shell shaded, multisampled) {:.1f} ms: {:.2f}x faster than plain\n",
        fur->now, fur->flipNow, fur->multisampled, fur->flipMultisampled, fur->plain,
        fur->plain / fur->now);
  return *fur;
}

Result<void> bench(BenchOptions o) {
  if (auto r = checkRenderSettings(o.size, o.time, o.msaa); !r) return r.error();
  if (o.frames < 1 || o.frames > 100000)
    return makeError("--frames {}: expected 1 to 100000", o.frames);
  auto size = parseSize(o.size);
  auto scenes = chooseScenes(o.scenes);
  if (!scenes) return scenes.error();
  const std::vector<std::shared_ptr<const SceneSpec>>& chosen = *scenes;
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  // glibc would hand llvmpipe's per-frame memory back and fault it in again (2x slower frames).
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 1 << 30);

  auto start = Clock::now();
  auto context = createHeadlessContext({});
  if (!context) return context.error();
  double contextMs = msSince(start);
  const GlInfo& info = (*context)->info();
  o.msaa = resolveMsaa(o.msaa);  // what every figure below is taken at
  if (!o.json) printBenchHeader(info, *size, o);
  auto all = benchScenes(chosen, o, *size, *shaderDir);
  if (!all) return all.error();
  std::vector<VsOther> compared[2];
  for (Other kind : {Other::Raw, Other::Floor}) {
    if (!(kind == Other::Raw ? o.vsRaw : o.vsFloor)) continue;
    auto r = vsOthers(kind, chosen, o, *size, *shaderDir);
    if (!r) return r.error();
    compared[int(kind)] = std::move(*r);
  }
  std::optional<FurMethods> fur;
  if (std::any_of(chosen.begin(), chosen.end(), [](const auto& d) { return d->name == "fur"; })) {
    auto r = benchFurMethods(o, *size, *shaderDir);
    if (!r) return r.error();
    fur = *r;
  }
  std::vector<FurSweepPoint> sweep;
  if (o.furSweep) {
    auto r = furSweep(o, *size, *shaderDir);
    if (!r) return r.error();
    sweep = std::move(*r);
    if (!o.json) printFurSweep(sweep);
  }
  if (o.json)
    fmt::print("{}", benchJson({.info = info,
                                .size = *size,
                                .msaa = o.msaa,
                                .frames = o.frames,
                                .contextMs = contextMs,
                                .scenes = *all,
                                .raw = compared[0],
                                .floor = compared[1],
                                .fur = fur ? &*fur : nullptr,
                                .sweep = sweep}));
  else
    printBenchFooter(contextMs);
  return {};
}

}  // namespace

// The scenes named, or all of them.
Result<std::vector<std::shared_ptr<const SceneSpec>>> chooseScenes(
    const std::vector<std::string>& names) {
  std::vector<std::shared_ptr<const SceneSpec>> chosen;
  for (const std::string& name : names) {
    auto d = openScene(name);
    if (!d) return d.error();
    chosen.push_back(*d);
  }
  if (chosen.empty())
    for (const SceneSpec& d : builtinScenes())
      chosen.push_back(std::shared_ptr<const SceneSpec>(std::shared_ptr<const SceneSpec>(), &d));
  return chosen;
}

int runBench(const BenchOptions& options) {
  return exitCode(bench(options));
}

}  // namespace shadelab
