// CPU benchmarks (Google Benchmark): the reference tracer's rays per second and FLIP's pixels
// per second. Run: build/release/bench/bench_cpu (numbers name this machine; no test asserts
// a time).
#include <benchmark/benchmark.h>

#include "compare/metrics.h"
#include "demos/demo.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

Scene demoScene(const char* name) {
  const Demo* demo = findDemo(name);
  Params params = demoParams(*demo);
  std::vector<std::string> warnings;
  return *buildDemo(*demo, params, 0.5f, warnings);
}

// Camera, bounce and shadow rays per second, on the teapot scene at 640x360, 1 spp.
void traceScene(benchmark::State& state, const char* name, bool shadows) {
  Scene scene = demoScene(name);
  scene.shadows = shadows;
  uint64_t rays = 0;
  for (auto _ : state) {
    auto r =
        traceScene(scene, {.width = 640, .height = 360, .spp = 1, .threads = int(state.range(0))});
    rays += r->rays;
    benchmark::DoNotOptimize(r->image.pixels.data());
  }
  state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
}
void BM_TraceDiffuse(benchmark::State& s) {
  traceScene(s, "diffuse", false);
}
void BM_TraceDiffuseShadows(benchmark::State& s) {
  traceScene(s, "diffuse", true);
}
void BM_TraceEnvmap(benchmark::State& s) {
  traceScene(s, "envmap", false);
}
BENCHMARK(BM_TraceDiffuse)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TraceDiffuseShadows)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TraceEnvmap)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Flip(benchmark::State& state) {
  Image8 a = Image8::create(640, 360, 3, 100), b = a;
  for (size_t i = 0; i < b.pixels.size(); i += 5) b.pixels[i] = 180;
  for (auto _ : state) benchmark::DoNotOptimize(computeFlip(a, b)->mean);
  state.counters["pixels/s"] =
      benchmark::Counter(double(state.iterations()) * 640 * 360, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Flip)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shadelab

BENCHMARK_MAIN();
