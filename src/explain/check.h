// `shadelab check` (docs/explain.md): the physics the built-in shaders are held to, run against
// any shader put in a technique's place. Each property is a small scene made to show one class
// of mistake — irradiance falling as 1/d, a normal left in model space, a back face lit from
// the wrong side — drawn by the rasterizer with the shader and by the tracer (the same
// equations, on the CPU), and compared pixel by pixel on the object under test. A failed
// property says the mistake in one sentence and where on the object it shows.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include "base/error.h"

#include "scene/material.h"
#include "scene/scene.h"

namespace shadelab {

// A shader in a technique's place: its files (no fragment shader: the technique's own), fed as
// a custom shader is (raster/feeds.h), with the technique's defines, pass and tracing.
struct CheckedShader {
  Technique technique = Technique::Diffuse;
  std::string fragment, vertex;
  // `--as brdf`: the brdf's physics over direction pairs (brdf_report.h); checkShader with
  // technique Custom then judges the entry point's plumbing around it (falloff, spot,
  // directional, shadow), its own shader on the tracer's hits too.
  bool brdf = false;
};

enum class PropertyStatus { Passed, Failed, NotJudged };
// "passed", "failed" or "not judged", as `check --json` and grade's rows write it.
const char* statusName(PropertyStatus status);

struct PropertyResult {
  std::string name;       // "falloff"
  std::string statement;  // what must hold: "irradiance falls as 1/d^2 and with N.L"
  PropertyStatus status = PropertyStatus::Passed;
  std::string mistake;  // failed: the physical mistake, one sentence; not judged: what failed first
  std::string where;    // failed: where on the test object, with both values there
  int compared = 0;     // the object's pixels compared
  int off = 0;          // ... that differ from the reference by more than kCheckTolerance
  // A brdf's property (`check --as brdf`: the pairs compared and past the limit): its figure,
  // and the direction pair (L, V) where it is worst.
  std::optional<float> value;
  std::optional<std::pair<glm::vec3, glm::vec3>> worst;
};

struct CheckReport {
  Technique technique = Technique::Diffuse;
  std::vector<PropertyResult> properties;
  std::vector<std::string> warnings;  // what the shader leaves unfed (raster/feeds.h)
  std::string as;           // what it was checked as where that is not a technique: "brdf"
  std::string detailsJson;  // a JSON object `check --json` carries as "details" (brdf's figures)
  bool passed() const;
};

struct CheckDesc {
  std::string shaderDir;  // the built-in shaders: the other programs, and includes
  int size = 64;          // each property's picture: size x size pixels, one sample each
  // Where to write each judged property's pictures (NAME.shader.png, NAME.reference.png); empty:
  // nowhere.
  std::string imagesDir;
  // The lecture's properties alone: not the lab's spots, suns and shadows.
  bool lectureOnly = false;
};

// A pixel is off where a channel differs by more than this many 8-bit sRGB codes; a property
// fails where more than kCheckOffShare of its object's pixels (away from its outline) are off.
inline constexpr int kCheckTolerance = 3;
inline constexpr float kCheckOffShare = 0.04f;

// The techniques `check` takes, and each one's properties in the order they run.
bool checkable(Technique technique);
std::vector<std::string> checkPropertyNames(Technique technique);

// More loop iterations than any lab shader takes in one invocation, and fewer than llvmpipe's
// cap on one loop (65535), so that a loop the driver would cut short is seen.
inline constexpr int kLoopLimit = 50000;
// Needs a current GL context. The pixels whose shading ran past kLoopLimit loop iterations
// (explain/instrument.h guardLoops): the scene drawn with every loop counted, without what draws no
// shader of its own (shadow maps, the sky). Safe on a GPU: no loop runs past the limit. On
// WebGL2, which counts no samples, 1 where any pixel looped.
Result<uint64_t> loopedPixels(Scene scene, glm::ivec2 size, const std::string& shaderDir);
// "an endless loop: N pixels ran more than ..."
std::string endlessLoop(uint64_t pixels);

// Needs a current GL context. Fails when the shader does not compile or link (the driver's
// message, as render gives it) or the size is out of range.
Result<CheckReport> checkShader(const CheckedShader& shader, const CheckDesc& desc);

// The report as `check --json` writes it (docs/explain.md), and as `check` prints it: a line a
// property ("pass falloff: ..."), its mistake and where, then "N of M properties hold as ...".
std::string checkReportJson(const CheckReport& report, const CheckedShader& shader);
std::vector<std::string> describeCheckReport(const CheckReport& report,
                                             const std::string& fragment);

}  // namespace shadelab
