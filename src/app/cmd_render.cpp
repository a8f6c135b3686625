// `shadelab render`: scenes to image files, headless.
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <regex>
#include <string_view>

#include <fmt/format.h>

#include "app/app.h"
#include "app/progress.h"
#include "base/clip.h"
#include "base/file.h"
#include "base/image_io.h"
#include "builtin/scene_spec.h"
#include "explain/watch.h"
#include "gpu/context.h"
#include "raster/renderer.h"
#include "scene/system_values.h"
#include "scenefile/scene_file.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;

// --timings: where a render's wall time goes, phase by phase, on stderr.
class PhaseTimer {
 public:
  explicit PhaseTimer(bool on) : on_(on) {}
  void phase(std::string_view name) {
    auto now = std::chrono::steady_clock::now();
    if (on_)
      fmt::print(stderr, "{:>8.1f} ms  {}\n",
                 std::chrono::duration<double, std::milli>(now - last_).count(), name);
    last_ = now;
  }

 private:
  bool on_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

struct Job {
  std::shared_ptr<const SceneSpec> spec;
  Scene scene;
  Params params;
  std::string output;
};

// The output name of frame `frame`: the pattern's %d (%04d, ...) filled in, if it has one.
std::string frameOutput(const std::string& pattern, int frame) {
  size_t at = pattern.find('%');
  if (at == std::string::npos) return pattern;
  size_t d = pattern.find('d', at);
  std::string spec = pattern.substr(at + 1, d - at - 1);
  int width = spec.empty() ? 0 : std::atoi(spec.c_str());
  return pattern.substr(0, at) + fmt::format("{:0{}}", frame, width) + pattern.substr(d + 1);
}

// A pattern is "%d" or "%0Nd", once.
bool isFramePattern(const std::string& output) {
  static const std::regex pattern(R"(^[^%]*%(0\d{0,2})?d[^%]*$)");
  return std::regex_match(output, pattern);
}

// Everything that can be checked without GL: scenes, params, meshes, textures, outputs.
Result<std::vector<Job>> prepareJobs(const RenderOptions& o, float time) {
  std::vector<std::shared_ptr<const SceneSpec>> chosen;
  if (o.all) {
    if (o.output.empty()) return makeError("render --all: pass -o DIR for the images");
    if (isClipFile(o.output))
      return makeError("-o {}: render --all writes images into a folder, not a clip", o.output);
    std::error_code ec;
    if (fs::exists(o.output, ec) && !fs::is_directory(o.output, ec))
      return makeError("-o {}: is a file, expected a folder for --all", o.output);
    for (const SceneSpec& d : builtinScenes())
      chosen.push_back(std::shared_ptr<const SceneSpec>(std::shared_ptr<const SceneSpec>(), &d));
  } else {
    if (o.scene.empty())
      return makeError("render: name a scene (see `shadelab list`) or pass --all");
    auto d = openScene(o.scene);
    if (!d) return d.error();
    chosen.push_back(*d);
  }
  std::vector<Job> jobs;
  for (const auto& spec : chosen) {
    auto built = buildSceneWithSets(*spec, o.sets, time);
    if (!built) return built.error();
    std::string stem = sceneStem(*spec);
    std::string output = o.all ? (fs::path(o.output) / (stem + ".png")).string()
                               : (o.output.empty() ? stem + ".png" : o.output);
    jobs.push_back({spec, std::move(built->scene), std::move(built->params), output});
  }
  if (o.all) {
    std::error_code ec, ignored;
    fs::create_directories(o.output, ec);
    if (!fs::is_directory(o.output, ignored))
      return makeError("-o {}: cannot create folder: {}", o.output, ec.message());
  }
  for (const Job& job : jobs) {
    if (job.output.find('%') != std::string::npos && !isFramePattern(job.output))
      return makeError("-o {}: a frame pattern has one %d or %0Nd", job.output);
    if (isClipFile(job.output)) {  // a clip: every frame encoded into it
      fs::path parent = fs::path(job.output).parent_path();
      std::error_code ec;
      if (!parent.empty() && !fs::is_directory(parent, ec))
        return makeError("-o {}: folder '{}' does not exist", job.output, parent.string());
      continue;
    }
    if (auto r = checkOutputFile(frameOutput(job.output, 0)); !r) return r.error();
  }
  return jobs;
}

// --watch FILE:LINE:EXPR and --nan-map: the scene's explanation in place of its picture.
Result<void> renderExplained(const RenderOptions& o, glm::ivec2 size,
                             const std::string& shaderDir) {
  if (o.all || o.frames != 1) return makeError("--watch and --nan-map take one scene, one frame");
  auto jobs = prepareJobs(o, o.time);
  if (!jobs) return jobs.error();
  Job& job = jobs->front();
  auto context = createHeadlessContext({.debug = o.glDebug || kDebugBuild});
  if (!context) return context.error();
  std::optional<WatchMap> watched;
  if (!o.watch.empty()) {
    auto watch = parseShaderWatch(o.watch);
    if (!watch) return watch.error();
    auto map = renderWatch(job.scene, size, shaderDir, *watch);
    if (!map) return map.error();
    if (map->reached == 0)
      return makeError(
          "--watch {}:{}: the line never ran in this scene (is the file one of "
          "its shaders, and the line inside a function that runs?)",
          watch->file, watch->line);
    fmt::print("{}\n", watchSummary(*watch, *map));
    if (!o.nanMap) {
      if (auto r = saveImage(watchImage(*map), job.output); !r) return r.error();
      fmt::print("{}\n", job.output);
      return {};
    }
    watched = std::move(*map);
  }
  auto map = renderNanMap(job.scene, size, shaderDir);
  if (!map) return map.error();
  if (watched) markWatched(*map, *watched);
  if (auto r = saveImage(map->image, job.output); !r) return r.error();
  fmt::print("NaN {} pixels (magenta), infinite {} (orange), negative {} (cyan){}\n{}\n", map->nans,
             map->infinities, map->negatives, watched ? ": the color or the watched value" : "",
             job.output);
  return {};
}

// A job whose output is a clip: frame f at time + f / fps, each encoded as it is drawn.
Result<Image8> renderClip(Renderer& renderer, Job& job, const RenderOptions& o,
                          std::time_t started) {
  auto clip = ClipWriter::create(
      {.path = job.output, .width = renderer.width(), .height = renderer.height(), .fps = o.fps});
  if (!clip) return clip.error();
  Progress progress("render", o.frames);
  Image8 image;
  for (int f = 0; f < o.frames; ++f) {
    advanceFrame(*job.spec, job.params, job.scene, o.time, f, o.fps, started);
    renderer.render(job.scene);
    image = renderer.readback();
    if (auto r = (*clip)->add(image); !r) return r.error();
    progress.step(f + 1);
  }
  if (auto r = (*clip)->finish(); !r) return r.error();
  progress.done();
  fmt::print("{}\n", job.output);
  return image;
}

// One job's frames drawn in order; each written where the output has a %, else the last.
Result<Image8> renderJob(Renderer& renderer, Job& job, const RenderOptions& o, PhaseTimer& timer,
                         std::time_t started) {
  if (auto r = renderer.upload(job.scene); !r)
    return makeError("{}: {}", job.spec->name, r.error().message);
  for (const std::string& w : renderer.warnings())
    std::fprintf(stderr, "shadelab: %s: warning: %s\n", job.spec->name.c_str(), w.c_str());
  timer.phase(fmt::format("{}: upload (programs linked, meshes, textures)", job.spec->name));
  if (isClipFile(job.output)) return renderClip(renderer, job, o, started);
  Image8 image;
  bool each = job.output.find('%') != std::string::npos;
  Progress progress("render", o.frames >= 30 ? o.frames : 0);
  for (int f = 0; f < o.frames; ++f) {
    advanceFrame(*job.spec, job.params, job.scene, o.time, f, o.fps, started);
    renderer.render(job.scene);
    progress.step(f + 1);
    if (!each && f + 1 < o.frames) continue;
    image = renderer.readback();
    timer.phase(fmt::format("{}: frame and readback (the driver compiles at the first draw)",
                            job.spec->name));
    std::string output = frameOutput(job.output, f);
    if (auto r = saveImage(image, output); !r) return r.error();
    timer.phase(fmt::format("{}: image written", job.spec->name));
    fmt::print("{}\n", output);
  }
  return image;
}

Result<void> render(const RenderOptions& o) {
  PhaseTimer timer(o.timings);
  if (auto r = checkRenderSettings(o.size, o.time, o.msaa); !r) return r.error();
  if (o.frames < 1 || o.frames > 100000)
    return makeError("--frames {}: expected 1 to 100000", o.frames);
  if (!(o.fps > 0.0f && o.fps <= 1000.0f))
    return makeError("--fps {}: expected more than 0, at most 1000", o.fps);
  auto size = parseSize(o.size);
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  if (!o.watch.empty() || o.nanMap) return renderExplained(o, *size, *shaderDir);
  // The scenes are built (procedural textures, meshes: CPU work) on a second thread while this
  // one creates the GL context (Mesa loading LLVM: ~0.1 s): `render diffuse` 0.35 -> 0.31 s.
  // A bad scene or Param is still reported before anything is drawn, and before a context error.
  auto preparing = std::async(std::launch::async, [&] { return prepareJobs(o, o.time); });
  auto context = createHeadlessContext({.debug = o.glDebug || kDebugBuild});
  auto jobs = preparing.get();
  if (!jobs) return jobs.error();
  if (!context) return context.error();
  timer.phase("GL context (and beside it the scenes built: meshes, textures)");
  auto renderer = Renderer::create({.shaderDir = *shaderDir,
                                    .strictFeeds = o.strict,
                                    .width = size->x,
                                    .height = size->y,
                                    .msaa = o.msaa});
  if (!renderer) return renderer.error();
  timer.phase("renderer (targets, shaders read)");

  // --timings: the first frame's passes too, each finished (glFinish) as it ends.
  if (o.timings)
    renderer->setPassObserver([&timer](const char* pass) {
      glFinish();
      timer.phase(fmt::format("  pass {}", pass));
    });
  std::vector<std::pair<std::string, Image8>> rendered;
  const std::time_t started = std::time(nullptr);
  for (Job& job : *jobs) {
    auto image = renderJob(*renderer, job, o, timer, started);
    if (!image) return image.error();
    if (o.all) rendered.emplace_back(job.spec->name, std::move(*image));
  }
  if (o.all) {
    std::string sheet = (fs::path(o.output) / "contact-sheet.png").string();
    if (auto r = savePng(createContactSheet(rendered, 320), sheet); !r) return r.error();
    fmt::print("{}\n", sheet);
  }
  if ((*context)->debugLog().errorCount() > 0)
    return makeError("{} OpenGL error(s) while rendering (printed above)",
                     (*context)->debugLog().errorCount());
  return {};
}

}  // namespace

int runRender(const RenderOptions& options) {
  return exitCode(render(options));
}

}  // namespace shadelab
