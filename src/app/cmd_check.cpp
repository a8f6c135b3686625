// `shadelab check SHADER.frag --as TECHNIQUE`: the physics the built-in shaders are held to,
// run against a student's shader in that technique's place (check/check.h). Exit 0 when every
// property holds, 1 when one fails, 2 when the shader does not compile or link.
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.h"
#include "check/check.h"
#include "gpu/context.h"

namespace shadelab {

namespace {

using Json = nlohmann::ordered_json;

const char* statusName(PropertyStatus s) {
  return s == PropertyStatus::Passed ? "pass" : s == PropertyStatus::Failed ? "FAIL" : "skip";
}

Json reportJson(const CheckOptions& o, const CheckReport& r) {
  Json props = Json::array();
  for (const PropertyResult& p : r.properties) {
    Json j = {{"name", p.name},
              {"holds", p.statement},
              {"status", p.status == PropertyStatus::Passed   ? "passed"
                         : p.status == PropertyStatus::Failed ? "failed"
                                                              : "not judged"},
              {"compared", p.compared},
              {"off", p.off}};
    if (!p.mistake.empty()) j["mistake"] = p.mistake;
    if (!p.where.empty()) j["where"] = p.where;
    props.push_back(j);
  }
  return {{"shader", o.fragment},
          {"vertex", o.vertex},
          {"as", std::string(techniqueName(r.technique))},
          {"passed", r.passed()},
          {"properties", props},
          {"warnings", r.warnings}};
}

Result<CheckReport> check(const CheckOptions& o) {
  auto technique = parseTechnique(o.as);
  if (!technique || !checkable(*technique))
    return makeError("--as '{}': expected diffuse, phong, blinn-phong, normalmap, envmap or fur", o.as);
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
    fmt::print("{}\n", reportJson(options, *report).dump(2));
  } else {
    for (const std::string& w : report->warnings) fmt::print(stderr, "shadelab: warning: {}\n", w);
    int failed = 0;
    for (const PropertyResult& p : report->properties) {
      fmt::print("{} {}: {}\n", statusName(p.status), p.name, p.statement);
      if (p.status == PropertyStatus::Failed) ++failed;
      if (!p.mistake.empty()) fmt::print("     {}\n", p.mistake);
      if (!p.where.empty()) fmt::print("     {}\n", p.where);
    }
    fmt::print("{}: {} of {} properties hold as {}\n", options.fragment,
               report->properties.size() - size_t(failed) -
                   size_t(std::count_if(report->properties.begin(), report->properties.end(),
                                        [](const PropertyResult& p) {
                                          return p.status == PropertyStatus::NotJudged;
                                        })),
               report->properties.size(), techniqueName(report->technique));
  }
  return report->passed() ? 0 : 1;
}

}  // namespace shadelab
