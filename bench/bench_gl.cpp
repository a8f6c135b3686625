// GL benchmarks (Google Benchmark) of what the explain tools do through the driver: the BRDF
// lab's `brdf --json` (512 directions, 19 albedo angles) on examples/ggx.frag and on a BRDF
// Explorer file. Run: build/release/bench/bench_gl (numbers name this machine and its driver; no
// test asserts a time).
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include "explain/brdf_eval.h"
#include "explain/brdf_report.h"
#include "gpu/context.h"

namespace shadelab {
namespace {

const std::string kRoot = SHADELAB_SOURCE_DIR;

// What `brdf FILE --json` does after the context: the scene, the program, the measurements, the
// JSON. The evaluations a second counts the driver's work alone.
void brdfJson(benchmark::State& state, const std::string& file) {
  auto context = createHeadlessContext({});
  if (!context) return state.SkipWithError(context.error().message.c_str());
  size_t samples = 0;
  for (auto _ : state) {
    auto subject = openBrdf(kRoot + "/" + file, {}, kRoot + "/shaders");
    if (!subject) return state.SkipWithError(subject.error().message.c_str());
    auto physics = analyzeBrdf(subject->evaluator->function());
    if (!physics) return state.SkipWithError(physics.error().message.c_str());
    benchmark::DoNotOptimize(brdfReportJson(*physics, file, subject->params));
    samples += physics->samples;
  }
  state.counters["evaluations/s"] =
      benchmark::Counter(double(samples), benchmark::Counter::kIsRate);
  state.SetLabel((*context)->info().renderer);
}

void BM_BrdfJsonGgx(benchmark::State& s) {
  brdfJson(s, "examples/ggx.frag");
}
void BM_BrdfJsonBlinnPhongBrdfFile(benchmark::State& s) {
  brdfJson(s, "tests/data/brdf/blinnphong.brdf");
}
BENCHMARK(BM_BrdfJsonGgx)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BrdfJsonBlinnPhongBrdfFile)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace shadelab

BENCHMARK_MAIN();
