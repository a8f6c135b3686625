// `shadelab bench`'s tables as text (app/bench_report.h), one row as each figure comes.
#include <fmt/format.h>

#include "app/app.h"
#include "app/bench_report.h"
#include "gpu/context.h"

namespace shadelab {

void printPasses(const SceneFigures& f) {
  if (f.passes.empty()) return;
  std::string row;
  for (const auto& [pass, ms] : f.passes) row += fmt::format(" {} {:.2f}", pass, ms);
  fmt::print("  passes (ms, each ended by glFinish):{} | frame {:.2f}\n", row, f.passFrameMs);
}

void printSceneRow(const SceneFigures& f) {
  fmt::print("{:<11} {:>9.1f} {:>22} {:>10.2f} {:>7.2f} {:>9.2f} {:>6} {:>10} {:>12} {:>8.0f}\n",
             f.name, f.firstFrameMs,
             fmt::format("{:.2f} ({:.1f}-{:.1f})", f.frameMs.median, f.frameMs.p10, f.frameMs.p90),
             f.submitMs.median, f.cpuMs.median, f.gpuMs.median, f.stats.drawCalls,
             f.stats.triangles, f.samplesPassed, f.peakMb);
}

void printVsOther(Other kind, const VsOther& r) {
  const char* other = kind == Other::Raw ? "the raw-GL reference" : "the floor program";
  if (!r.compared()) {
    fmt::print(
        "{}: {} draws another picture with these settings (FLIP {:.3f} > {}): not compared\n",
        r.scene, other, r.flip, kVsOtherFlip);
    return;
  }
  fmt::print(
      "{}, static frame against {}: {:.2f} ms against {:.2f}: {:.3f}x (FLIP {:.4f}); CPU on this "
      "thread {:.2f} ms against {:.2f}: our code {:+.2f} ms\n",
      r.scene, kind == Other::Raw ? "raw GL" : "its floor", r.framework, r.other,
      r.framework / r.other, r.flip, r.frameworkCpu, r.otherCpu, r.frameworkCpu - r.otherCpu);
}

void printFurSweep(const std::vector<FurSweepPoint>& sweep) {
  fmt::print(
      "fur sweep, ms per frame, as drawn / shells multisampled / plain (speedup over "
      "plain):\n{:>10}",
      "shells");
  for (int i = 0; i < 4; ++i) fmt::print(" {:>24}", sweep[size_t(i)].shells);
  for (size_t i = 0; i < sweep.size(); ++i) {
    const FurSweepPoint& p = sweep[i];
    if (i % 4 == 0) fmt::print("\n{:>10}", fmt::format("{}x{}", p.size.x, p.size.y));
    fmt::print(" {:>24}", fmt::format("{:.0f} / {:.0f} / {:.0f} ({:.2f}x)", p.m.now,
                                      p.m.multisampled, p.m.plain, p.m.plain / p.m.now));
  }
  fmt::print("\n");
}

void printBenchHeader(const GlInfo& info, glm::ivec2 size, const BenchOptions& o) {
  fmt::print("{} | {} | {}x{}, {}x MSAA, {} frames each (frame: bounded by glFinish)\n",
             info.renderer, info.version, size.x, size.y, o.msaa, o.frames);
  fmt::print("{:<11} {:>9} {:>22} {:>10} {:>7} {:>9} {:>6} {:>10} {:>12} {:>8}\n", "scene",
             "first ms", "frame ms (p10-p90)", "submit ms", "cpu ms", "gpu ms", "draws",
             "triangles", "samples", "peak MB");
}

void printBenchFooter(double contextMs) {
  fmt::print(
      "context creation {:.1f} ms. submit: the render() call itself (a software driver "
      "rasterizes inside it); cpu: this thread's CPU time per frame (ours and the driver's "
      "front end); gpu: GL_TIME_ELAPSED (0 where the driver does not time); "
      "samples: passed the depth test in all passes\n",
      contextMs);
}

}  // namespace shadelab
