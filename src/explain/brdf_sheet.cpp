// The BRDF lab's sheet: a header, then the plots on the first row and the pictures on the second.
#include "explain/brdf_sheet.h"

#include <algorithm>

#include <fmt/format.h>

#include "explain/brdf_report.h"
#include "explain/plot_canvas.h"

namespace shadelab {

namespace {

constexpr Rgb kBackground{12, 13, 17}, kTitle{236, 238, 244}, kText{180, 184, 194};
constexpr Rgb kPass{120, 220, 140}, kFail{250, 110, 100};
constexpr int kGap = 14, kTitleHeight = 16, kHeaderHeight = 84;

std::string joined(const std::vector<std::string>& items, size_t width) {
  std::string line;
  for (const std::string& item : items) {
    if (line.size() + item.size() + 2 > width) return line + " ...";
    line += (line.empty() ? "" : "  ") + item;
  }
  return line;
}

void header(Canvas& c, const BrdfSheetDesc& desc, const BrdfPhysics& physics) {
  c.text(kGap, kGap, desc.title, kTitle, 2);
  size_t columns = size_t(std::max(20, (c.image.width - 2 * kGap) / 6));
  c.text(kGap, kGap + 22, joined(desc.params, columns), kText);
  int x = kGap;
  for (const PropertyResult& p : brdfProperties(physics)) {
    bool pass = p.status == PropertyStatus::Passed;
    std::string s = fmt::format("{} {}", pass ? "pass" : "FAIL", p.name);
    c.text(x, kGap + 38, s, pass ? kPass : kFail);
    x += Canvas::textWidth(s) + 18;
  }
  float theta = 0.0f, top = largestAlbedo(physics, &theta);
  c.text(kGap, kGap + 52,
         fmt::format("largest albedo {:.3f} at {:g} deg; reciprocity {:.2g}; {} evaluations", top,
                     theta, physics.reciprocity.value, physics.samples),
         kText);
}

}  // namespace

Image8 brdfSheet(const BrdfSheetDesc& desc, const BrdfPhysics& physics, const BrdfPlotData& data,
                 const BrdfPictures& pictures) {
  int p = desc.panel, cell = p + kTitleHeight + kGap;
  Canvas c = Canvas::create(3 * p + 4 * kGap, kHeaderHeight + 2 * cell + kGap, kBackground);
  header(c, desc, physics);
  struct Panel {
    std::string title;
    Image8 picture;
  };
  Panel panels[] = {{"polar lobes (f_r)", polarPanel(data, p).image},
                    {"albedo (r, g, b)", albedoPanel(physics, p).image},
                    {"theta_h/theta_d slice", slicePanel(data, p).image},
                    {fmt::format("3D lobe, L at {:g}", kLobeIncidence), pictures.lobe},
                    {"lit sphere", pictures.sphere},
                    {fmt::format("traced, {} spp", desc.spp), pictures.teapot}};
  for (int i = 0; i < 6; ++i) {
    int x = kGap + (i % 3) * (p + kGap), y = kHeaderHeight + (i / 3) * cell;
    c.text(x, y, panels[i].title, kTitle);
    c.blit(panels[i].picture, x, y + kTitleHeight);
  }
  return std::move(c.image);
}

}  // namespace shadelab
