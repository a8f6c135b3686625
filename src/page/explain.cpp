// The page's explain tools (web/app.js's explain bar): the watch and the NaN map, the probe, the
// live reference and its FLIP map, check; each as the desktop's command computes it.
#include <emscripten/emscripten.h>

#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "compare/metrics.h"
#include "explain/brdf_eval.h"
#include "explain/check.h"
#include "explain/probe_report.h"
#include "explain/watch.h"
#include "page/page.h"
#include "trace/tracer.h"

using namespace shadelab;
using namespace shadelab::page;

extern "C" {

// `--watch FILE:LINE:EXPR` on the page (explain/watch.h): the expression's value at every pixel of
// the scene posed at t, at the canvas's size, computed by the driver from an instrumented copy
// of the programs. Returns {summary, arity, reached, nans, infinities, finite, min, max} (the
// false-color map in shadelab_image) or {error}.
EMSCRIPTEN_KEEPALIVE const char* shadelab_watch(const char* spec, float t) {
  App& a = app();
  if (!a.live->hasScene()) return giveError("no scene to watch");
  auto watch = parseShaderWatch(spec);
  if (!watch) return giveError(watch.error().message);
  a.live->pose(t);
  const Renderer& r = a.live->renderer();
  auto map = renderWatch(a.live->scene(), {r.width(), r.height()}, kShaderDir, *watch);
  if (!map) return giveError(map.error().message);
  a.watch = *watch;
  a.watched = std::move(*map);
  keepImage(watchImage(*a.watched));
  const WatchMap& m = *a.watched;
  Json j = {{"summary", watchSummary(*watch, m)},
            {"arity", m.arity},
            {"reached", m.reached},
            {"nans", m.nans},
            {"infinities", m.infinities},
            {"finite", m.finite},
            {"min", vec3Json(m.min)},
            {"max", vec3Json(m.max)},
            {"width", m.width},
            {"height", m.height}};
  return give(j.dump());
}

// The last watch's value at pixel (x, y), from the top left: {ran, components, value}.
EMSCRIPTEN_KEEPALIVE const char* shadelab_watch_at(int x, int y) {
  const App& a = app();
  if (!a.watched || x < 0 || y < 0 || x >= a.watched->width || y >= a.watched->height)
    return give("null");
  const WatchMap& m = *a.watched;
  int c = m.components[size_t(y) * size_t(m.width) + size_t(x)];
  glm::vec3 v = m.at(x, y);
  Json value = Json::array();
  for (int k = 0; k < std::min(3, c); ++k) value.push_back(numberJson(v[k]));
  return give(Json{{"ran", c > 0}, {"components", c}, {"value", value}}.dump());
}

// No watch: the NaN map marks the color alone again.
EMSCRIPTEN_KEEPALIVE void shadelab_watch_clear() {
  app().watch.reset();
  app().watched.reset();
}

// `--nan-map` on the page: the pixels of the scene posed at t whose linear color (or, while a
// watch is on, the watched value) is NaN, infinite or negative. Returns {nans, infinities,
// negatives} (the map in shadelab_image) or {error}.
EMSCRIPTEN_KEEPALIVE const char* shadelab_nan_map(float t) {
  App& a = app();
  if (!a.live->hasScene()) return giveError("no scene for a NaN map");
  a.live->pose(t);
  const Renderer& r = a.live->renderer();
  auto map = renderNanMap(a.live->scene(), {r.width(), r.height()}, kShaderDir);
  if (!map) return giveError(map.error().message);
  if (a.watched && a.watched->width == map->image.width && a.watched->height == map->image.height)
    markWatched(*map, *a.watched);
  keepImage(map->image);
  return give(Json{{"nans", map->nans},
                   {"infinities", map->infinities},
                   {"negatives", map->negatives},
                   {"width", map->image.width},
                   {"height", map->image.height}}
                  .dump());
}

// `probe --pixel X,Y` on the page: what pixel (x, y) of the canvas (from the top left) sees in
// the scene posed at t — the terms, the page's own value there, the tracer's (over its BVH, the
// pixel's window alone, at `spp`) and FLIP there, the watch's value while a watch is on — as
// `probe --json` writes it, with "lines" (its text) added; or {error}.
EMSCRIPTEN_KEEPALIVE const char* shadelab_probe(int x, int y, float t, int spp) {
  App& a = app();
  if (!a.live->hasScene()) return giveError("no scene to probe");
  a.live->pose(t);
  auto report = a.live->probe({.pixel = {x, y},
                               .redraw = true,  // the picture the page shows
                               .spp = spp,
                               .watch = a.watch ? &*a.watch : nullptr,
                               .watched = a.watched ? &*a.watched : nullptr});
  if (!report) return giveError(report.error().message);
  Json j = Json::parse(probeReportJson(*report));
  j["lines"] = describeProbeReport(*report);
  return give(j.dump());
}

// The live reference on the page (trace/stepped.h; the viewer's R): the scene posed at t traced
// at the canvas's size, a pass of 1 spp at a time, the passes averaged, for about `seconds` a
// call (the page calls it between frames). It starts over when the scene, a Param (the camera
// among them), a file or the size changes, and after the pass under way when only t does.
// Returns {spp, rows, height, rays_per_second, changed, restarted} (with `changed`, the mean in
// shadelab_image) or {error}.
EMSCRIPTEN_KEEPALIVE const char* shadelab_reference_step(float t, double seconds) {
  App& a = app();
  if (!a.live->hasScene()) return giveError("no scene to trace");
  a.live->pose(t);
  const Renderer& renderer = a.live->renderer();
  glm::ivec2 size(renderer.width(), renderer.height());
  if (!a.live->scene().passes.empty())
    return giveError("the scene's screen passes run over a trace in the desktop's viewer only");
  SteppedTrace& r = a.reference;
  ReferenceView view = a.live->referenceView(t);
  ReferenceRestart restart = referenceRestart(a.referenceView, view);
  // A new time waits for the pass under way (the page's steps trace a band of rows each).
  bool restarted = !r.started() || restart == ReferenceRestart::Now ||
                   (restart == ReferenceRestart::AfterPass && r.rowsDone() == 0 && r.spp() > 0);
  if (restarted) {
    a.referenceView = view;
    if (auto s = r.restart(a.live->scene(), size); !s) {
      a.referenceView.reset();
      return giveError(s.error().message);
    }
  }
  auto changed = r.step(seconds);
  if (!changed) return giveError(changed.error().message);
  if (*changed) keepImage(r.image());
  Json j = {{"spp", r.spp()},      {"rows", r.rowsDone()},
            {"height", size.y},    {"rays_per_second", r.raysPerSecond()},
            {"changed", *changed}, {"restarted", restarted}};
  return give(j.dump());
}

// R's third picture on the page: FLIP of the page's raster against the live reference at the
// spp it has reached. Returns {flip_mean, flip_max, spp} (the heat map in shadelab_image) or
// {error}.
EMSCRIPTEN_KEEPALIVE const char* shadelab_reference_flip() {
  App& a = app();
  const SteppedTrace& r = a.reference;
  if (r.spp() == 0) return giveError("the reference has no pass yet");
  a.live->render();
  Image8 raster = a.live->renderer().readback();
  auto flip = computeFlip(r.image(), raster);
  if (!flip) return giveError(flip.error().message);
  keepImage(flipHeatMap(flip->errors));
  return give(Json{{"flip_mean", flip->mean}, {"flip_max", flip->max}, {"spp", r.spp()}}.dump());
}

// `check FRAGMENT [--vertex VERTEX] --as TECHNIQUE` on the page (explain/check.h): the
// technique's physics properties run against the shader files (the editor's, in the page's file
// system; vertex "" the lab's own). Returns the report as `check --json` writes it, with "lines"
// (its text) added; or {error} (a compile error at its line, a technique check does not take).
EMSCRIPTEN_KEEPALIVE const char* shadelab_check(const char* fragment, const char* vertex,
                                                const char* technique) {
  if (std::string(technique) == "brdf") {  // the file's brdf over direction pairs
    if (!std::filesystem::is_regular_file(fragment))
      return giveError(fmt::format("{}: no such shader file", fragment));
    auto report = checkBrdf(fragment, {}, kShaderDir);
    if (!report) return giveError(report.error().message);
    Json j = Json::parse(checkReportJson(*report, {.fragment = fragment}));
    j["lines"] = describeCheckReport(*report, fragment);
    return give(j.dump());
  }
  auto t = parseTechnique(technique);
  if (!t || !checkable(*t))
    return giveError(fmt::format(
        "check as '{}': expected diffuse, phong, blinn-phong, normalmap, envmap, fur or brdf",
        technique));
  CheckedShader shader{.technique = *t, .fragment = fragment, .vertex = vertex};
  for (const std::string* f : {&shader.fragment, &shader.vertex})
    if (!f->empty() && !std::filesystem::is_regular_file(*f))
      return giveError(fmt::format("{}: no such shader file", *f));
  auto report = checkShader(shader, {.shaderDir = kShaderDir});
  if (!report) return giveError(report.error().message);
  Json j = Json::parse(checkReportJson(*report, shader));
  j["lines"] = describeCheckReport(*report, shader.fragment);
  return give(j.dump());
}

}  // extern "C"
