// The class at a glance on grade's index.html (docs/explain.md, "The class at a glance"): inline
// SVG, no network. The FLIP distribution with the pass mark, each property's pass rate (which
// mistakes the class makes), and with a rubric the scores' histogram.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace shadelab {

// One <figure> a plot, each an <svg class="plot" id="..."> whose bars are <rect class="bar">
// with a <title> saying what they count.
std::string classPlots(const std::vector<nlohmann::ordered_json>& rows, float flipMax);

}  // namespace shadelab
