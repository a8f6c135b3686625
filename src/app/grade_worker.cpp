// One submission of `shadelab grade`, in its own process: its reads confined to its folder, the
// lab's shaders and the reference, graded (explain/grade_submission.h), and the row written as
// <report>/<name>/result.json.
#include <algorithm>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.h"
#include "app/grade.h"
#include "base/clip.h"
#include "base/file.h"
#include "base/image_io.h"
#include "explain/grade_submission.h"
#include "scenefile/scene_file.h"

namespace shadelab {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// --frames N: the frames as a clip for the feedback page (WebM: what a browser plays), made at
// the first frame's size.
struct FrameClip {
  std::string path;
  float fps;
  std::unique_ptr<ClipWriter> writer;
  std::function<Result<void>(const Image8&)> adder() {
    return [this](const Image8& frame) -> Result<void> {
      if (!writer) {
        auto made = ClipWriter::create({.path = path,
                                        .width = frame.width,
                                        .height = frame.height,
                                        .fps = std::clamp(fps, 1.0f, 240.0f)});
        if (!made) return made.error();
        writer = std::move(*made);
      }
      return writer->add(frame);
    };
  }
  Result<void> finish(Json& row) {
    if (auto r = writer->finish(); !r) return r;
    row["clip"] = "clip.webm";
    return {};
  }
};

}  // namespace

int runGradeWorker(const GradeOptions& o) {
  auto run = [&]() -> Result<void> {
    auto size = parseSize(o.size);
    if (!size) return size.error();
    auto shaderDir = findShaderDir(o.shaderDir);
    if (!shaderDir) return shaderDir.error();
    std::string name = fs::path(fs::absolute(o.worker).lexically_normal()).filename().string();
    std::string out = (fs::path(o.output) / name).string();
    // Nothing outside the submission is read, whatever names it (a model's material library, a
    // glTF's buffers): only the lab's shaders, the reference's folder and the report are.
    std::vector<std::string> readable = {fs::absolute(o.worker).lexically_normal().string(),
                                         *shaderDir,
                                         fs::absolute(o.output + "/reference.png").string()};
    if (isSceneFile(o.reference))
      readable.push_back(fs::absolute(o.reference).parent_path().string());
    confineReads(readable);
    std::error_code ec;
    fs::create_directories(out + "/checks", ec);  // check's pictures, for the feedback page
    auto reference = loadImage8(o.output + "/reference.png");
    if (!reference) return reference.error();
    Json row;
    FrameClip clip{out + "/clip.webm", o.fps};
    Result<GradedSubmission> g = gradeSubmission({.reference = o.reference,
                                                  .as = o.as,
                                                  .size = *size,
                                                  .time = o.time,
                                                  .frames = o.frames,
                                                  .fps = o.fps,
                                                  .flipMax = o.flipMax,
                                                  .trace = o.trace,
                                                  .shaderDir = *shaderDir,
                                                  .imagesDir = out + "/checks",
                                                  .eachFrame = clip.adder()},
                                                 o.worker, *reference);
    if (g && !firstRefusedRead().empty())  // a loader went on without it: still the mistake
      g = makeError("{}: outside the submission's folder (named by one of its files)",
                    firstRefusedRead());
    if (g && clip.writer)
      if (auto r = clip.finish(g->row); !r) return r.error();
    if (g) {
      row = std::move(g->row);
      if (auto r = savePng(g->render, out + "/render.png"); !r) return r.error();
      if (auto r = savePng(g->heat, out + "/heat.png"); !r) return r.error();
    } else {
      row = {{"submission", name}, {"passed", false}, {"error", g.error().message}};
    }
    return writeFileAtomic(out + "/result.json", row.dump(2) + "\n");
  };
  return exitCode(run());
}

}  // namespace shadelab
