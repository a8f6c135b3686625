// The viewer's recording (V, --record): the picture the window shows, without its panel, a
// frame of the clip every frame drawn, at 60 frames a second (base/clip.h).
#include <cstdio>

#include <fmt/format.h>

#include "app/viewer_state.h"

namespace shadelab {

namespace {
constexpr double kRecordFps = 60.0;
}

Result<void> Viewer::State::startRecording(const std::string& path) {
  auto clip = ClipWriter::create({.path = path,
                                  .width = window.renderSize.x,
                                  .height = window.renderSize.y,
                                  .fps = kRecordFps});
  if (!clip) return clip.error();
  recording = {std::move(*clip), path, window.renderSize, 0};
  fmt::print(stderr, "shadelab: recording {} (V stops)\n", path);
  return {};
}

Result<void> Viewer::State::stopRecording() {
  if (!recording.clip) return {};
  auto clip = std::move(recording.clip);
  if (auto r = clip->finish(); !r) return r.error();
  fmt::print("{}\n", recording.path);
  std::fflush(stdout);
  fmt::print(stderr, "shadelab: recorded {} frames to {}\n", recording.frames, recording.path);
  return {};
}

void Viewer::State::recordFrame() {
  if (!recording.clip) return;
  if (window.renderSize != recording.size) {  // a clip keeps one size: the window's has changed
    fmt::print(stderr, "shadelab: recording: the window was resized; the clip ends here\n");
    if (auto r = stopRecording(); !r)
      fmt::print(stderr, "shadelab: recording: {}\n", r.error().message);
    return;
  }
  if (auto r = recording.clip->add(picture()); !r) {
    fmt::print(stderr, "shadelab: recording: {}\n", r.error().message);
    recording.clip.reset();
    return;
  }
  ++recording.frames;
}

}  // namespace shadelab
