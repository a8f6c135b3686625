// `shadelab render`: scenes to image files, headless.
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include <fmt/format.h>

#include "app/app.h"
#include "base/file.h"
#include "base/image_io.h"
#include "demos/demo.h"
#include "gpu/context.h"
#include "raster/renderer.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;

struct Job {
  const Demo* demo;
  Scene scene;
  std::string output;
};

// Everything that can be checked without GL: scenes, params, meshes, textures, outputs.
Result<std::vector<Job>> prepareJobs(const RenderOptions& o, float time) {
  std::vector<const Demo*> chosen;
  if (o.all) {
    if (o.output.empty()) return makeError("render --all: pass -o DIR for the images");
    std::error_code ec;
    if (fs::exists(o.output, ec) && !fs::is_directory(o.output, ec))
      return makeError("-o {}: is a file, expected a folder for --all", o.output);
    for (const Demo& d : demos()) chosen.push_back(&d);
  } else {
    if (o.scene.empty())
      return makeError("render: name a scene (see `shadelab list`) or pass --all");
    const Demo* d = findDemo(o.scene);
    if (!d) return makeError("unknown scene '{}' (see `shadelab list`)", o.scene);
    chosen.push_back(d);
  }
  std::vector<Job> jobs;
  for (const Demo* demo : chosen) {
    auto built = buildDemoWithSets(*demo, o.sets, time);
    if (!built) return built.error();
    std::string output = o.all ? (fs::path(o.output) / (demo->name + ".png")).string()
                               : (o.output.empty() ? demo->name + ".png" : o.output);
    jobs.push_back({demo, std::move(built->scene), output});
  }
  if (o.all) {
    std::error_code ec, ignored;
    fs::create_directories(o.output, ec);
    if (!fs::is_directory(o.output, ignored))
      return makeError("-o {}: cannot create folder: {}", o.output, ec.message());
  }
  for (const Job& job : jobs)
    if (auto r = checkOutputFile(job.output); !r) return r.error();
  return jobs;
}

Result<void> render(const RenderOptions& o) {
  if (auto r = checkRenderSettings(o.size, o.time, o.msaa); !r) return r.error();
  auto size = parseSize(o.size);
  auto jobs = prepareJobs(o, o.time);
  if (!jobs) return jobs.error();
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();

  auto context = createHeadlessContext({.debug = o.glDebug || kDebugBuild});
  if (!context) return context.error();
  auto renderer = Renderer::create(
      {.shaderDir = *shaderDir, .width = size->x, .height = size->y, .msaa = o.msaa});
  if (!renderer) return renderer.error();

  std::vector<std::pair<std::string, Image8>> rendered;
  for (Job& job : *jobs) {
    if (auto r = renderer->upload(job.scene); !r)
      return makeError("{}: {}", job.demo->name, r.error().message);
    renderer->render(job.scene);
    Image8 image = renderer->readback();
    if (auto r = saveImage(image, job.output); !r) return r.error();
    fmt::print("{}\n", job.output);
    if (o.all) rendered.emplace_back(job.demo->name, std::move(image));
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
  if (auto r = render(options); !r) {
    fmt::print(stderr, "shadelab: {}\n", r.error().message);
    return kExitUsage;
  }
  return 0;
}

}  // namespace shadelab
