// The BRDF lab's sheet (`shadelab brdf -o plots.png`): its six views, labelled, under a header
// naming the file, its Params and what the checks found.
#pragma once

#include <string>
#include <vector>

#include "base/image.h"
#include "explain/brdf_analysis.h"
#include "explain/brdf_plots.h"

namespace shadelab {

struct BrdfSheetDesc {
  std::string title;                // the file
  std::vector<std::string> params;  // "name=value"
  int panel = 256;                  // each view, pixels a side
  int spp = 16;                     // the traced teapot's samples per pixel
};

struct BrdfPictures {
  Image8 sphere, lobe, teapot;  // panel x panel, RGB8
};

Image8 brdfSheet(const BrdfSheetDesc& desc, const BrdfPhysics& physics, const BrdfPlotData& data,
                 const BrdfPictures& pictures);

}  // namespace shadelab
