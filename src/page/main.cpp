// The page's program (web/index.html, web/app.js): the rasterizer drawing a scene into the
// page's <canvas id="canvas"> through WebGL2, driven from JavaScript by the functions below
// (Module.ccall): the context, the scene, its Params, frames and edits. The explain tools' calls
// are in explain.cpp.
#include <emscripten/emscripten.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <string_view>
#include <vector>

#include "base/file.h"
#include "builtin/scene_spec.h"
#include "explain/shaded_trace.h"
#include "gpu/gl.h"
#include "page/page.h"
#include "scene/system_values.h"

namespace shadelab::page {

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

}  // namespace shadelab::page

using namespace shadelab;
using namespace shadelab::page;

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
  // The live reference runs a custom material's own shader on this context (its records pass).
  a.reference.setShading(referenceShading(kShaderDir));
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
  for (const SceneSpec& d : builtinScenes())
    j.push_back({{"name", d.name}, {"description", d.description}});
  return give(j.dump());
}

// A built-in scene by name, or a scene file in the page's file system; its Params at their
// defaults, posed at time t.
EMSCRIPTEN_KEEPALIVE int shadelab_load(const char* nameOrPath, float t) {
  app().frames = 0;  // iFrame starts again with the scene, as its buffers do
  app().lastTime = t;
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

// A key went down or came up on the page: its JavaScript key code (Shadertoy's keyboard).
EMSCRIPTEN_KEEPALIVE void shadelab_key(int code, int down) {
  if (app().live->hasScene()) app().live->key(code, down != 0);
}

// The page's pointer over the canvas for the next frame: its pixel from the bottom left, and
// whether the button is held (Shadertoy's iMouse).
EMSCRIPTEN_KEEPALIVE void shadelab_pointer(float x, float y, int down) {
  if (app().live->hasScene()) app().live->pointer({x, y}, down != 0);
}

// Draws the scene at time t into the canvas; `live` (the page playing): the fur trails what is
// on screen, as in the viewer's window (else its lag is the animation's, as headless).
EMSCRIPTEN_KEEPALIVE void shadelab_frame(float t, int live) {
  App& a = app();
  if (!a.live->hasScene()) return;
  if (live)
    a.live->poseTrailing(t, emscripten_get_now() / 1000.0);
  else
    a.live->pose(t);
  a.live->frameInputs(a.frames++, std::max(0.0f, t - a.lastTime), std::chrono::system_clock::now());
  a.lastTime = t;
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
  auto r = app().live->editFile(path, text, t);
  return give(r ? std::string() : r.error().message);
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
