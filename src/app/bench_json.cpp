// `bench --json`: the report written with nlohmann (names escaped, numbers as JSON numbers).
#include <cmath>

#include <nlohmann/json.hpp>

#include "app/bench_report.h"

namespace shadelab {

namespace {

using Json = nlohmann::ordered_json;

// Milliseconds to the microsecond, FLIP to four places: what the measurement can tell apart.
double ms(double v) {
  return std::round(v * 1000.0) / 1000.0;
}
double flip(double v) {
  return std::round(v * 10000.0) / 10000.0;
}

Json spread(const Spread& s) {
  return {{"median", ms(s.median)},
          {"p10", ms(s.p10)},
          {"p90", ms(s.p90)},
          {"min", ms(s.min)},
          {"max", ms(s.max)}};
}

Json scene(const SceneFigures& f) {
  Json j = {{"name", f.name},
            {"first_frame_ms", ms(f.firstFrameMs)},
            {"frame_ms", spread(f.frameMs)},
            {"submit_ms", spread(f.submitMs)},
            {"thread_cpu_ms", spread(f.cpuMs)},
            {"gpu_timer_ms", spread(f.gpuMs)},
            {"draw_calls", f.stats.drawCalls},
            {"triangles", f.stats.triangles},
            {"samples_passed", f.samplesPassed},
            {"peak_rss_mb", std::round(f.peakMb * 10.0) / 10.0}};
  if (!f.passes.empty()) {
    Json passes = Json::object();
    for (const auto& [pass, t] : f.passes) passes[pass] = ms(t);
    j["passes_ms"] = passes;
    j["passes_frame_ms"] = ms(f.passFrameMs);
  }
  return j;
}

Json vsOther(const VsOther& r, const std::string& other) {
  return {{"scene", r.scene},
          {"framework_ms", ms(r.framework)},
          {other + "_ms", ms(r.other)},
          {"ratio", r.compared() ? Json(ms(r.framework / r.other)) : Json(nullptr)},
          {"framework_cpu_ms", ms(r.frameworkCpu)},
          {other + "_cpu_ms", ms(r.otherCpu)},
          {"flip", flip(r.flip)},
          {"compared", r.compared()}};
}

Json furMethods(const FurMethods& m) {
  return {{"ms", ms(m.now)},         {"shells_multisampled_ms", ms(m.multisampled)},
          {"plain_ms", ms(m.plain)}, {"speedup", ms(m.plain / m.now)},
          {"flip", flip(m.flipNow)}, {"shells_multisampled_flip", flip(m.flipMultisampled)}};
}

}  // namespace

std::string benchJson(const BenchReport& r) {
  Json j = {{"renderer", r.info.renderer},  {"version", r.info.version},
            {"size", {r.size.x, r.size.y}}, {"msaa", r.msaa},
            {"frames", r.frames},           {"context_ms", ms(r.contextMs)},
            {"scenes", Json::array()}};
  for (const SceneFigures& f : r.scenes) j["scenes"].push_back(scene(f));
  for (auto [key, other, list] :
       {std::tuple{"vs_raw", "raw", &r.raw}, {"vs_floor", "floor", &r.floor}}) {
    if (list->empty()) continue;
    j[key] = Json::array();
    for (const VsOther& v : *list) j[key].push_back(vsOther(v, other));
  }
  if (r.fur) j["fur_methods"] = furMethods(*r.fur);
  if (!r.sweep.empty()) {
    j["fur_sweep"] = Json::array();
    for (const FurSweepPoint& p : r.sweep) {
      Json m = furMethods(p.m);
      j["fur_sweep"].push_back({{"size", {p.size.x, p.size.y}},
                                {"shells", p.shells},
                                {"ms", m["ms"]},
                                {"shells_multisampled_ms", m["shells_multisampled_ms"]},
                                {"plain_ms", m["plain_ms"]},
                                {"flip", m["flip"]}});
    }
  }
  return j.dump(2) + "\n";
}

}  // namespace shadelab
