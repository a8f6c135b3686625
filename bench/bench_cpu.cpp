// CPU benchmarks (Google Benchmark): the reference tracer's rays per second and FLIP's pixels
// per second. Run: build/release/bench/bench_cpu (numbers name this machine; no test asserts
// a time).
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include "base/pcg.h"
#include "builtin/scene_spec.h"
#include "compare/metrics.h"
#include "import/obj.h"
#include "scene/teapot.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

Scene builtinScene(const char* name) {
  const SceneSpec* spec = findBuiltinScene(name);
  Params params = defaultParams(*spec);
  std::vector<std::string> warnings;
  return *buildScene(*spec, params, 0.5f, warnings);
}

// Camera, bounce and shadow rays per second, on the teapot scene at 640x360, 1 spp.
void traceScene(benchmark::State& state, const char* name, bool shadows) {
  Scene scene = builtinScene(name);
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

void BM_TeapotTessellation(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(createTeapot({.subdivisions = int(state.range(0))}));
}
BENCHMARK(BM_TeapotTessellation)->Arg(12)->Arg(32)->Unit(benchmark::kMillisecond);

void BM_Tangents(benchmark::State& state) {
  Mesh teapot = createTeapot({.subdivisions = 32});
  for (auto _ : state) {
    Mesh m = teapot;
    computeTangents(m);
    benchmark::DoNotOptimize(m.tangents.data());
  }
  state.counters["vertices/s"] = benchmark::Counter(
      double(state.iterations()) * double(teapot.vertexCount()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Tangents)->Unit(benchmark::kMillisecond);

// The teapot written as OBJ text, parsed (prescan, tinyobjloader, our checks, normals, tangents).
void BM_ObjImport(benchmark::State& state) {
  Mesh teapot = createTeapot({.subdivisions = 32});
  std::string text;
  for (glm::vec3 p : teapot.positions) text += fmt::format("v {} {} {}\n", p.x, p.y, p.z);
  for (glm::vec2 t : teapot.uvs) text += fmt::format("vt {} {}\n", t.x, t.y);
  for (glm::vec3 n : teapot.normals) text += fmt::format("vn {} {} {}\n", n.x, n.y, n.z);
  for (size_t i = 0; i < teapot.indices.size(); i += 3) {
    text += "f";
    for (int k = 0; k < 3; ++k)
      text += fmt::format(" {0}/{0}/{0}", teapot.indices[i + size_t(k)] + 1);
    text += "\n";
  }
  for (auto _ : state) benchmark::DoNotOptimize(parseObj(text, "teapot.obj", ""));
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(text.size()));
}
BENCHMARK(BM_ObjImport)->Unit(benchmark::kMillisecond);

void BM_Flip(benchmark::State& state) {
  Image8 a = Image8::create(640, 360, 3, 100), b = a;
  for (size_t i = 0; i < b.pixels.size(); i += 5) b.pixels[i] = 180;
  for (auto _ : state) benchmark::DoNotOptimize(computeFlip(a, b)->mean);
  state.counters["pixels/s"] =
      benchmark::Counter(double(state.iterations()) * 640 * 360, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Flip)->Unit(benchmark::kMillisecond);

// What `compare` computes for a pair (FLIP, PSNR, SSIM), at 1920x1080 over every core: its
// time per megapixel ("ms/MP") is the figure the README reports.
void BM_Compare1080p(benchmark::State& state) {
  Pcg32 rng(3);
  Image8 a = Image8::create(1920, 1080, 3), b = a;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    a.pixels[i] = uint8_t(96 + (rng.nextU32() & 63u));
    b.pixels[i] = uint8_t(a.pixels[i] ^ (rng.nextU32() & 15u));
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(computeFlip(a, b)->mean);
    benchmark::DoNotOptimize(*computePsnr(a, b));
    benchmark::DoNotOptimize(*computeSsim(a, b));
  }
  // Thousandths of a megapixel per second, inverted: milliseconds per megapixel.
  state.counters["ms/MP"] =
      benchmark::Counter(double(state.iterations()) * 1920 * 1080 / 1e9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Compare1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace shadelab

BENCHMARK_MAIN();
