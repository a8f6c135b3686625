// The page's program (web/index.html, web/app.js): the rasterizer drawing a scene into the
// page's <canvas id="canvas"> through WebGL2, driven from JavaScript by the functions below
// (Module.ccall). Strings returned stay valid until the next call that returns one.
#include <emscripten/emscripten.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/file.h"
#include "check/check.h"
#include "compare/metrics.h"
#include "demos/demo.h"
#include "gpu/context.h"
#include "gpu/gl.h"
#include "live/live_scene.h"
#include "raster/watch.h"
#include "scene/system_values.h"
#include "trace/probe.h"
#include "trace/stepped.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

using Json = nlohmann::json;

constexpr const char* kShaderDir = "/shadelab/shaders";

struct App {
  std::unique_ptr<Context> context;
  std::optional<LiveScene> live;  // the scene, its Params and the renderer (as the viewer's)
  std::string error;              // the last call's failure, "" when it succeeded
  std::string returned;           // what the last string-returning call returned
  // The frame's inputs (FrameInputs): the page's pointer, the frames drawn, the last frame's t.
  bool pointerDown = false;
  int frames = 0;
  float lastTime = 0.0f;
  // The last watch (shadelab_watch) and the last picture made for the page to show (a watch's
  // false color or a NaN map), RGBA, top row first.
  std::optional<ShaderWatch> watch;
  std::optional<WatchMap> watched;
  std::vector<uint8_t> rgba;
  // The live reference (shadelab_reference_step): its view (the scene, its Params, edits and
  // size) and time; `edits` counts loads and file edits.
  SteppedTrace reference;
  std::string referenceView;
  float referenceTime = 0.0f;
  uint64_t edits = 0;
};

App& app() {
  static App a;
  return a;
}

const char* give(std::string text) {
  app().returned = std::move(text);
  return app().returned.c_str();
}

int fail(const std::string& message) {
  app().error = message;
  std::fprintf(stderr, "shadelab: %s\n", message.c_str());
  return 0;
}

Json valueJson(const ParamValue& v) {
  if (auto* b = std::get_if<bool>(&v)) return *b;
  if (auto* i = std::get_if<int>(&v)) return *i;
  if (auto* f = std::get_if<float>(&v)) return *f;
  if (auto* c = std::get_if<glm::vec3>(&v)) return Json::array({c->x, c->y, c->z});
  return std::get<std::string>(v);
}

Json vec3Json(glm::vec3 v) {
  return Json::array({v.x, v.y, v.z});
}

// JSON's numbers have no NaN or infinity: those values as the strings "NaN", "Inf", "-Inf".
Json numberJson(float v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0.0f ? "Inf" : "-Inf";
  return v;
}

void keepImage(const Image8& image) {
  App& a = app();
  a.rgba.assign(size_t(image.width) * size_t(image.height) * 4, 255);
  for (size_t i = 0, n = size_t(image.width) * size_t(image.height); i < n; ++i)
    for (size_t k = 0; k < 3; ++k)
      a.rgba[i * 4 + k] =
          image
              .pixels[i * size_t(image.channels) + std::min<size_t>(k, size_t(image.channels) - 1)];
}

// {"error": message}: what the watch and NaN-map calls return when they fail (the page shows it).
const char* giveError(const std::string& message) {
  return give(Json{{"error", message}}.dump());
}

// 1 where `r` succeeded, else 0 with its message for shadelab_error.
int done(const Result<void>& r) {
  if (!r) return fail(r.error().message);
  app().error.clear();
  return 1;
}

}  // namespace
}  // namespace shadelab

using namespace shadelab;

extern "C" {

// A renderer of another size (the canvas is resized by the page).
EMSCRIPTEN_KEEPALIVE int shadelab_resize(int width, int height) {
  return done(app().live->resize({width, height}));
}

// The context on #canvas and a renderer of width x height (msaa 0: the default samples), with
// the WebGL extensions named in `without` (comma-separated) left off: the fallbacks' tests.
EMSCRIPTEN_KEEPALIVE int shadelab_init(int width, int height, int msaa, const char* without) {
  App& a = app();
  std::vector<std::string> off;
  for (std::string_view rest = without; !rest.empty();) {
    size_t comma = rest.find(',');
    off.emplace_back(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  }
  auto context = createWebContext("#canvas", false, off);
  if (!context) return fail(context.error().message);
  a.context = std::move(*context);
  a.live.emplace(kShaderDir, msaa);
  return shadelab_resize(width, height);
}

EMSCRIPTEN_KEEPALIVE const char* shadelab_error() {
  return app().error.c_str();
}

// The shown scene's warnings (unfed uniforms and attributes among them), as a JSON array.
EMSCRIPTEN_KEEPALIVE const char* shadelab_warnings() {
  Json j = Json::array();
  for (const std::string& w : app().live->warnings()) j.push_back(w);
  return give(j.dump());
}

// The renderer, the driver and the extensions the page enabled, as JSON.
EMSCRIPTEN_KEEPALIVE const char* shadelab_info() {
  const GlInfo& info = app().context->info();
  Json j = {{"vendor", info.vendor},
            {"renderer", info.renderer},
            {"version", info.version},
            {"glsl", info.glsl},
            {"msaa", app().live->renderer().msaa()},
            {"float_targets", hasGlExtension("GL_EXT_color_buffer_float")},
            {"anisotropic", hasGlExtension("GL_EXT_texture_filter_anisotropic")},
            {"clip_distances", hasClipDistances()}};
  return give(j.dump());
}

// The built-in scenes: [{name, description}].
EMSCRIPTEN_KEEPALIVE const char* shadelab_scenes() {
  Json j = Json::array();
  for (const Demo& d : demos()) j.push_back({{"name", d.name}, {"description", d.description}});
  return give(j.dump());
}

// A built-in scene by name, or a scene file in the page's file system; its Params at their
// defaults, posed at time t.
EMSCRIPTEN_KEEPALIVE int shadelab_load(const char* nameOrPath, float t) {
  app().frames = 0;  // iFrame starts again with the scene, as its buffers do
  app().lastTime = t;
  ++app().edits;
  return done(app().live->open(nameOrPath, t));
}

// One Param, as `--set` takes it ("light0.pos=2,6,1"); the scene is rebuilt, unless `rebuild`
// is 0 for a Param that posing applies every frame (the camera's: the orbit camera).
EMSCRIPTEN_KEEPALIVE int shadelab_set(const char* assignment, float t, int rebuildScene) {
  return done(app().live->set(assignment, t, rebuildScene != 0));
}

// The orbit camera, the viewer's (scene/orbit.h): the camera Params turned by a drag of
// (dx, dy) pixels and zoomed by `zoomSteps` notches (positive: closer).
EMSCRIPTEN_KEEPALIVE void shadelab_orbit(float dx, float dy, float zoomSteps) {
  if (app().live->hasScene()) app().live->orbit({dx, dy}, zoomSteps);
}

// The scene's Params: [{name, type, value, default, min, max, choices, description}].
EMSCRIPTEN_KEEPALIVE const char* shadelab_params() {
  Json j = Json::array();
  for (const Param& p : app().live->params().list()) {
    Json e = {{"name", p.name},
              {"type", paramTypeName(p.type)},
              {"value", valueJson(p.value)},
              {"default", valueJson(p.defaultValue)},
              {"description", p.description}};
    if (p.type == ParamType::Int || p.type == ParamType::Float || p.type == ParamType::Vec3 ||
        p.type == ParamType::Color) {
      e["min"] = p.min;
      e["max"] = p.max;
    }
    if (p.type == ParamType::Choice) e["choices"] = p.choices;
    j.push_back(std::move(e));
  }
  return give(j.dump());
}

// Draws the scene at time t into the canvas.
// The page's pointer over the canvas for the next frame: its pixel from the bottom left, and
// whether the button is held (Shadertoy's iMouse).
EMSCRIPTEN_KEEPALIVE void shadelab_pointer(float x, float y, int down) {
  App& a = app();
  if (!a.live->hasScene()) return;
  FrameInputs& in = a.live->scene().inputs;
  in.mouse = nextShadertoyMouse(in.mouse, a.pointerDown, down != 0, {x, y});
  a.pointerDown = down != 0;
}

EMSCRIPTEN_KEEPALIVE void shadelab_frame(float t) {
  App& a = app();
  if (!a.live->hasScene()) return;
  a.live->pose(t);
  FrameInputs& in = a.live->scene().inputs;
  in.frame = a.frames++;
  in.timeDelta = std::max(0.0f, t - a.lastTime);
  a.lastTime = t;
  in.date = shadertoyDate(std::time(nullptr));
  a.live->render();
  a.live->renderer().output().blitToWindow(a.context->framebufferSize());
}

// What the editor offers: the scene file when the scene is one, then the files the scene's
// programs are built from (includes too).
EMSCRIPTEN_KEEPALIVE const char* shadelab_files() {
  return give(Json(app().live->editableFiles()).dump());
}

// A file's new text, written: the scene file is loaded again (its Params keep their values,
// posed at t), a shader rebuilds every program. On an error the last good scene or programs keep
// drawing and the error (file:line: message) is returned; "" when it took.
EMSCRIPTEN_KEEPALIVE const char* shadelab_edit_file(const char* path, const char* text, float t) {
  if (auto w = writeFileAtomic(path, text); !w) return give(w.error().message);
  ++app().edits;
  LiveScene& live = *app().live;
  auto r = live.isTheSceneFile(path) ? live.reloadSceneFile(t) : live.renderer().reloadShaders();
  return give(r ? std::string() : r.error().message);
}

// `--watch FILE:LINE:EXPR` on the page (raster/watch.h): the expression's value at every pixel of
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
  const Scene& scene = a.live->scene();
  Renderer& renderer = a.live->renderer();
  const int w = renderer.width(), h = renderer.height();
  auto tracer =
      scene.passes.empty()
          ? Tracer::create(scene)
          : Result<std::unique_ptr<Tracer>>(makeError(
                "the scene's screen passes run over a trace in the desktop's probe only"));
  // One world (one BVH build) for the terms and the trace where the scene can be traced.
  auto terms =
      tracer ? probePixel(scene, (*tracer)->world(), w, h, x, y) : probePixel(scene, w, h, x, y);
  if (!terms) return giveError(terms.error().message);
  a.live->render();  // the picture the page shows, read back as `render` writes it
  Image8 raster = renderer.readback();
  ProbeReport report{.terms = std::move(*terms), .pixel = {x, y}, .size = {w, h}};
  report.raster = pixelValue(raster, nullptr, x, y);
  // The tracer over the pixels FLIP at (x, y) reads (flipAt's window), each as in a whole trace.
  const FlipWindow win = flipWindow(x, y, w, h);
  TraceDesc desc{.width = w, .height = h, .spp = spp};
  desc.region = {.x = win.x, .y = win.y, .width = win.width, .height = win.height};
  auto traced = tracer ? (*tracer)->trace(desc) : Result<TraceResult>(tracer.error());
  if (traced) {
    report.tracer = pixelValue(traced->image, &traced->linear, x, y);
    auto f = flipAt(traced->image, raster, x, y);
    if (!f) return giveError(f.error().message);
    report.flip = *f;
  } else {
    report.tracerError = traced.error().message;
  }
  if (a.watched && a.watched->width == w && a.watched->height == h) {
    size_t i = size_t(y) * size_t(w) + size_t(x);
    report.watched = ProbeReport::Watched{
        .watch = *a.watch, .components = a.watched->components[i], .value = a.watched->values[i]};
  }
  Json j = Json::parse(probeReportJson(report));
  j["lines"] = describeProbeReport(report);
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
  std::string view = fmt::format("{}|{}|{}x{}|", a.live->demo().name, a.edits, size.x, size.y);
  for (const Param& p : a.live->params().list())
    view += p.name + "=" + valueJson(p.value).dump() + ";";
  if (!a.live->scene().passes.empty())
    return giveError("the scene's screen passes run over a trace in the desktop's viewer only");
  SteppedTrace& r = a.reference;
  bool restarted = false;
  if (!r.started() || view != a.referenceView ||
      (t != a.referenceTime && r.rowsDone() == 0 && r.spp() > 0)) {
    a.referenceView = view;
    a.referenceTime = t;
    restarted = true;
    if (auto s = r.restart(a.live->scene(), size); !s) {
      a.referenceView.clear();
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

// `check FRAGMENT [--vertex VERTEX] --as TECHNIQUE` on the page (check/check.h): the
// technique's physics properties run against the shader files (the editor's, in the page's file
// system; vertex "" the lab's own). Returns the report as `check --json` writes it, with "lines"
// (its text) added; or {error} (a compile error at its line, a technique check does not take).
EMSCRIPTEN_KEEPALIVE const char* shadelab_check(const char* fragment, const char* vertex,
                                                const char* technique) {
  auto t = parseTechnique(technique);
  if (!t || !checkable(*t))
    return giveError(
        fmt::format("check as '{}': expected diffuse, phong, blinn-phong, normalmap, envmap or fur",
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

// The last picture made for the page (a watch's map, a NaN map): width * height RGBA bytes,
// top row first, in the module's memory until the next such call.
EMSCRIPTEN_KEEPALIVE const uint8_t* shadelab_image() {
  return app().rgba.data();
}

// GL errors since the last call (glGetError drained), as "name name ...", "" for none.
EMSCRIPTEN_KEEPALIVE const char* shadelab_gl_errors() {
  std::string names;
  for (GLenum e; (e = glGetError()) != GL_NO_ERROR;) {
    if (!names.empty()) names += " ";
    names += fmt::format("0x{:04x}", unsigned(e));
  }
  return give(names);
}

}  // extern "C"

int main() {
  return 0;  // the page calls shadelab_init when the module is ready
}
