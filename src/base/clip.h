// Clips: frames encoded through Debian's FFmpeg libraries (libavcodec, libavformat, libswscale),
// by the file's extension: .mp4 is H.264 (libx264, 4:2:0, CRF 16), .webm is VP9 (libvpx-vp9,
// CRF 24), .gif is a GIF whose one palette is built from every frame (exact where the clip has
// at most 256 colors, else a median cut). The clip is written under a temporary name and renamed
// when finished: nothing half-written is left. A library of its own (shadelab_clip), not on the
// web: the page records its canvas with the browser's MediaRecorder instead.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/image.h"

namespace shadelab {

// Whether the name ends in .mp4, .webm or .gif.
bool isClipFile(const std::string& path);

struct ClipDesc {
  std::string path;           // .mp4, .webm or .gif
  int width = 0, height = 0;  // every frame's; H.264 and VP9 take even sizes (an odd one is padded)
  double fps = 30.0;          // frames a second
};

class ClipWriter {
 public:
  // Fails with one line where the extension, size or rate is wrong or an encoder is missing.
  static Result<std::unique_ptr<ClipWriter>> create(const ClipDesc& desc);
  virtual ~ClipWriter() = default;
  // RGB (or RGBA, its alpha dropped) frames of the clip's size, in order.
  virtual Result<void> add(const Image8& frame) = 0;
  // Encodes what is left, writes the trailer and renames the clip into place.
  virtual Result<void> finish() = 0;
};

struct DecodedClip {
  std::vector<Image8> frames;  // RGB8, top row first
  double fps = 0.0;
  std::string codec;  // "h264", "vp9", "gif"
};
// Every frame of a clip, decoded with the same libraries (tests, `compare`).
Result<DecodedClip> readClip(const std::string& path);

}  // namespace shadelab
