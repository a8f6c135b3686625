// The tests' window into a clip, decoded with the libraries that wrote it (base/clip.h):
//   clip_frame CLIP             prints "frames N fps F codec C size WxH"
//   clip_frame CLIP K OUT.png   also writes frame K (from 0) as a PNG
// Exit 2 with one line on a clip that does not decode or a K past its end.
#include <cstdio>
#include <string>

#include "base/clip.h"
#include "base/image_io.h"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::fprintf(stderr, "usage: clip_frame CLIP [K OUT.png]\n");
    return 2;
  }
  auto clip = shadelab::readClip(argv[1]);
  if (!clip) {
    std::fprintf(stderr, "clip_frame: %s\n", clip.error().message.c_str());
    return 2;
  }
  const auto& f = clip->frames;
  std::printf("frames %zu fps %g codec %s size %dx%d\n", f.size(), clip->fps, clip->codec.c_str(),
              f.empty() ? 0 : f[0].width, f.empty() ? 0 : f[0].height);
  if (argc == 4) {
    size_t k = std::stoul(argv[2]);
    if (k >= f.size()) {
      std::fprintf(stderr, "clip_frame: frame %zu of %zu\n", k, f.size());
      return 2;
    }
    if (auto r = shadelab::savePng(f[k], argv[3]); !r) {
      std::fprintf(stderr, "clip_frame: %s\n", r.error().message.c_str());
      return 2;
    }
  }
  return 0;
}
