// `shadelab check SHADER.frag --as TECHNIQUE`: the physics the built-in shaders are held to,
// run against a student's shader in that technique's place (explain/check.h). Exit 0 when every
// property holds, 1 when one fails, 2 when the shader does not compile or link.
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "app/app.h"
#include "explain/brdf_eval.h"
#include "explain/check.h"
#include "gpu/context.h"

namespace shadelab {

namespace {

// `--as brdf`: the physics of the shader's brdf over direction pairs (explain/brdf_report.h).
Result<CheckReport> checkAsBrdf(const CheckOptions& o) {
  if (!o.vertex.empty()) return makeError("--vertex: a brdf has no vertex stage to check");
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  auto context = createHeadlessContext({.debug = kDebugBuild});
  if (!context) return context.error();
  return checkBrdf(o.fragment, {}, *shaderDir);
}

Result<CheckReport> check(const CheckOptions& o) {
  if (o.as == "brdf") return checkAsBrdf(o);
  auto technique = parseTechnique(o.as);
  if (!technique || !checkable(*technique))
    return makeError(
        "--as '{}': expected diffuse, phong, blinn-phong, normalmap, envmap, fur or brdf", o.as);
  for (const std::string* f : {&o.fragment, &o.vertex})
    if (!f->empty() && !std::filesystem::is_regular_file(*f))
      return makeError("{}: no such shader file", *f);
  if (!o.images.empty() && !std::filesystem::is_directory(o.images))
    return makeError("--images {}: not a folder", o.images);
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  auto context = createHeadlessContext({.debug = kDebugBuild});
  if (!context) return context.error();
  auto absolute = [](const std::string& f) {
    return f.empty() ? f : std::filesystem::absolute(f).string();
  };
  return checkShader(
      {.technique = *technique, .fragment = absolute(o.fragment), .vertex = absolute(o.vertex)},
      {.shaderDir = *shaderDir, .size = o.size, .imagesDir = o.images, .lectureOnly = o.lecture});
}

}  // namespace

int runCheck(const CheckOptions& options) {
  auto report = check(options);
  if (!report) return exitCode(report.error());
  if (options.json) {
    fmt::print("{}\n", checkReportJson(*report, {.technique = report->technique,
                                                 .fragment = options.fragment,
                                                 .vertex = options.vertex}));
  } else {
    for (const std::string& w : report->warnings) fmt::print(stderr, "shadelab: warning: {}\n", w);
    for (const std::string& line : describeCheckReport(*report, options.fragment))
      fmt::print("{}\n", line);
  }
  return report->passed() ? 0 : 1;
}

}  // namespace shadelab
