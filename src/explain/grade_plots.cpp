// The class plots: bars drawn as SVG rects, labelled, a title on each for its numbers.
#include "explain/grade_plots.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "explain/page_template.h"

namespace shadelab {

using Json = nlohmann::ordered_json;

namespace {

constexpr int kWidth = 360, kHeight = 160, kLeft = 34, kBottom = 24;

// Vertical bars over [lo, hi] in `counts.size()` bins; `mark` >= lo draws a dashed line there.
std::string histogram(const char* id, const char* title, const char* axis,
                      const std::vector<int>& counts, double lo, double hi, double mark) {
  int top = std::max(1, *std::max_element(counts.begin(), counts.end()));
  double plotW = kWidth - kLeft - 8, plotH = kHeight - kBottom - 18;
  double bw = plotW / double(counts.size());
  std::string svg = fmt::format(
      "<figure><svg class=\"plot\" id=\"{}\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\">", id,
      kWidth, kHeight, kWidth, kHeight);
  for (size_t i = 0; i < counts.size(); ++i) {
    double h = plotH * counts[i] / top, x = kLeft + bw * double(i);
    double a = lo + (hi - lo) * double(i) / double(counts.size());
    double b = lo + (hi - lo) * double(i + 1) / double(counts.size());
    svg += fmt::format(
        "<rect class=\"bar\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
        "fill=\"#4a7bd0\"><title>{:.3g} to {:.3g}: {}</title></rect>",
        x + 1, kHeight - kBottom - h, std::max(1.0, bw - 2), h, a, b, counts[i]);
  }
  if (mark >= lo && mark <= hi) {
    double x = kLeft + plotW * (mark - lo) / (hi - lo);
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"12\" y2=\"{1}\" stroke=\"#c33\" "
        "stroke-dasharray=\"4 3\"><title>the pass mark, {2}</title></line>",
        x, kHeight - kBottom, mark);
  }
  svg +=
      fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\">{:.3g}</text>", kLeft, kHeight - 8, lo);
  svg += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"end\">{:.3g}</text>",
                     kWidth - 8, kHeight - 8, hi);
  svg += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">{}</text>",
                     kLeft + plotW / 2, kHeight - 8, htmlEscaped(axis));
  svg += fmt::format("<text x=\"4\" y=\"12\" font-size=\"11\">{} at most</text>", top);
  return svg + fmt::format("</svg><figcaption>{}</figcaption></figure>", htmlEscaped(title));
}

std::string flipPlot(const std::vector<Json>& rows, float flipMax) {
  double hi = std::max(0.1, double(flipMax) * 2.0);
  for (const Json& r : rows)
    if (r.contains("flip") && r["flip"].is_number()) hi = std::max(hi, r["flip"].get<double>());
  hi = std::ceil(hi * 20.0) / 20.0;
  std::vector<int> counts(20, 0);
  for (const Json& r : rows)
    if (r.contains("flip") && r["flip"].is_number())
      ++counts[size_t(std::min(19, int(r["flip"].get<double>() / hi * 20.0)))];
  return histogram("flip-plot", "mean FLIP against the reference, submissions a bin", "mean FLIP",
                   counts, 0.0, hi, flipMax);
}

// A bar a property: the share of the submissions judged on it that hold it.
std::string passPlot(const std::vector<Json>& rows) {
  std::vector<std::string> names;
  std::vector<int> held, judged;
  for (const Json& r : rows)
    for (const Json& p : r.value("properties", Json::array())) {
      std::string n = p["name"].get<std::string>();
      auto it = std::find(names.begin(), names.end(), n);
      size_t i = size_t(it - names.begin());
      if (it == names.end()) names.push_back(n), held.push_back(0), judged.push_back(0);
      if (p["status"] == "not judged") continue;
      ++judged[i];
      held[i] += p["status"] == "passed";
    }
  int h = 18 + 16 * int(std::max<size_t>(1, names.size()));
  std::string svg = fmt::format(
      "<figure><svg class=\"plot\" id=\"pass-plot\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} "
      "{}\">",
      kWidth + 60, h, kWidth + 60, h);
  for (size_t i = 0; i < names.size(); ++i) {
    double share = judged[i] ? double(held[i]) / judged[i] : 0.0, y = 6.0 + 16.0 * double(i);
    svg +=
        fmt::format("<text x=\"118\" y=\"{:.0f}\" font-size=\"11\" text-anchor=\"end\">{}</text>",
                    y + 11, htmlEscaped(names[i]));
    svg += fmt::format(
        "<rect class=\"bar\" x=\"124\" y=\"{:.0f}\" width=\"{:.1f}\" height=\"12\" fill=\"{}\">"
        "<title>{}: {} of {} judged hold it</title></rect>",
        y, std::max(1.0, 240.0 * share), share < 0.5 ? "#c44" : "#3a9a4a", htmlEscaped(names[i]),
        held[i], judged[i]);
    svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"11\">{:.0f} %</text>",
                       130 + 240.0 * share, y + 11, share * 100.0);
  }
  return svg +
         "</svg><figcaption>each property's pass rate: the class's common mistakes are "
         "the short red bars</figcaption></figure>";
}

std::string scorePlot(const std::vector<Json>& rows) {
  double max = rows.front()["max"].get<double>();
  std::vector<int> counts(10, 0);
  for (const Json& r : rows)
    ++counts[size_t(std::clamp(int(r["score"].get<double>() / std::max(max, 1e-9) * 10.0), 0, 9))];
  return histogram("score-plot", "the rubric's scores, submissions a bin", "points", counts, 0.0,
                   max, -1.0);
}

}  // namespace

std::string classPlots(const std::vector<Json>& rows, float flipMax) {
  if (rows.empty()) return "";
  std::string out = "<section id=\"plots\">" + flipPlot(rows, flipMax) + passPlot(rows);
  if (rows.front().contains("score")) out += scorePlot(rows);
  return out + "</section>";
}

}  // namespace shadelab
