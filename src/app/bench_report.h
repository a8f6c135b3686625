// What `shadelab bench` measures, as plain data (cmd_bench.cpp measures, bench_json.cpp writes
// it as JSON).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "base/error.h"
#include "base/timing.h"
#include "builtin/scene_spec.h"
#include "gpu/context.h"
#include "raster/renderer.h"

namespace shadelab {

struct SceneFigures {
  std::string name;
  double firstFrameMs = 0;
  Spread frameMs, submitMs, cpuMs, gpuMs;
  RenderStats stats;
  uint64_t samplesPassed = 0;
  double peakMb = 0;
  // --passes: each pass's median ms, in the order render() runs them, and the frame they sum to.
  std::vector<std::pair<std::string, double>> passes;
  double passFrameMs = 0;
};

// --vs-raw and --vs-floor: the frame against another program's, timed in turn on one frame;
// compared only where the two pictures agree within kVsOtherFlip.
inline constexpr float kVsOtherFlip = 0.01f;
struct VsOther {
  std::string scene;
  double framework = 0, other = 0, frameworkCpu = 0, otherCpu = 0;
  float flip = 0.0f;    // the two pictures' difference
  std::string skipped;  // why the other program cannot draw the scene (then nothing was timed)
  bool compared() const { return skipped.empty() && flip <= kVsOtherFlip; }
};

// Fur drawn three ways: as the renderer draws it, with its shells multisampled, the plain way.
struct FurMethods {
  double now = 0, multisampled = 0, plain = 0;
  float flipNow = 0, flipMultisampled = 0;
};
struct FurSweepPoint {
  glm::ivec2 size;
  int shells;
  FurMethods m;
};

// Everything one run measured.
struct BenchReport {
  GlInfo info;
  glm::ivec2 size{0};
  int msaa = 0, frames = 0;
  double contextMs = 0;
  std::vector<SceneFigures> scenes;
  std::vector<VsOther> raw, floor;
  const FurMethods* fur = nullptr;
  std::vector<FurSweepPoint> sweep;
};

struct BenchOptions;
// Fur as drawn (back-facing shells culled, the shells drawn after the MSAA resolve) against the
// shells multisampled and the plain method, `frames` frames each (bench_fur.cpp).
Result<FurMethods> furMethods(const BenchOptions& o, glm::ivec2 size, const std::string& shaderDir,
                              int frames, std::optional<int> shells = {});
// The fur's cost against shell count and resolution (half, once and 1.5 times `base`).
Result<std::vector<FurSweepPoint>> furSweep(const BenchOptions& o, glm::ivec2 base,
                                            const std::string& shaderDir);

// The other program a frame is held against: the raw-GL reference or the floor program.
enum class Other { Raw, Floor };

// The scenes named, or all of them (cmd_bench.cpp).
Result<std::vector<std::shared_ptr<const SceneSpec>>> chooseScenes(
    const std::vector<std::string>& names);

// The text tables (bench_print.cpp).
void printPasses(const SceneFigures& f);
void printSceneRow(const SceneFigures& f);
void printVsOther(Other kind, const VsOther& r);
void printFurSweep(const std::vector<FurSweepPoint>& sweep);
void printBenchHeader(const GlInfo& info, glm::ivec2 size, const BenchOptions& o);
void printBenchFooter(double contextMs);

// The report as JSON text (`bench --json`).
std::string benchJson(const BenchReport& report);

}  // namespace shadelab
