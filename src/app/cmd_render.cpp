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

Result<glm::ivec2> parseSize(const std::string& text) {
  glm::ivec2 size(0);
  size_t x = text.find('x');
  auto number = [](std::string_view s, int& out) {
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && s.size() <= 6 && ec == std::errc() && end == s.data() + s.size();
  };
  std::string_view all(text);
  if (x == std::string::npos || !number(all.substr(0, x), size.x) ||
      !number(all.substr(x + 1), size.y))
    return makeError("--size '{}': expected WIDTHxHEIGHT, e.g. 1280x720", text);
  if (size.x < 1 || size.y < 1 || size.x > 16384 || size.y > 16384)
    return makeError("--size '{}': each side must be 1 to 16384 pixels", text);
  return size;
}

Result<void> checkOutputFile(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    return makeError("-o {}: is a folder, expected a file name", path);
  fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    return makeError("-o {}: folder '{}' does not exist", path, parent.string());
  std::string ext = fileExtension(path);
  if (ext != "png" && ext != "ppm" && ext != "pgm")
    return makeError("-o {}: unknown image type '.{}', expected .png, .ppm or .pgm", path, ext);
  return {};
}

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
    Params params = demoParams(*demo);
    for (const std::string& s : o.sets)
      if (auto r = params.assign(s); !r) return makeError("{}: {}", demo->name, r.error().message);
    std::vector<std::string> warnings;
    auto scene = buildDemo(*demo, params, time, warnings);
    for (const std::string& w : warnings) fmt::print(stderr, "shadelab: warning: {}\n", w);
    if (!scene) return makeError("{}: {}", demo->name, scene.error().message);
    std::string output = o.all ? (fs::path(o.output) / (demo->name + ".png")).string()
                               : (o.output.empty() ? demo->name + ".png" : o.output);
    jobs.push_back({demo, std::move(*scene), output});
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
  auto size = parseSize(o.size);
  if (!size) return size.error();
  if (!std::isfinite(o.time)) return makeError("--time: expected a finite number of seconds");
  if (o.msaa < 1 || o.msaa > 16 || (o.msaa & (o.msaa - 1)))
    return makeError("--msaa {}: expected 1, 2, 4, 8 or 16 samples per pixel", o.msaa);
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
