// grades.csv and index.html (explain/grade_report.h): the page's values from the rows, set into
// the template.
#include "explain/grade_report.h"

#include <algorithm>
#include <cctype>
#include <cstring>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "explain/grade_plots.h"
#include "explain/page_template.h"

namespace shadelab {

namespace {

using Json = nlohmann::ordered_json;

// A field of one line (a compiler's several lines joined by " | "), quoted where it must be.
std::string csvField(std::string s) {
  for (size_t i = 0; (i = s.find('\n', i)) != std::string::npos;) s.replace(i, 1, " | ");
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(const Json& v, const char* format) {
  return v.is_number() ? fmt::format(fmt::runtime(format), v.get<double>()) : "";
}

// Percent-encoded for a relative link (a folder's name may hold any character).
std::string href(std::string_view s) {
  std::string out;
  for (unsigned char c : s)
    out += std::isalnum(c) || std::strchr("-_.~", c) ? std::string(1, char(c))
                                                     : fmt::format("%{:02X}", c);
  return out;
}

// Every property any submission was checked on, in the order first met.
std::vector<std::string> checkedProperties(const std::vector<Json>& rows) {
  std::vector<std::string> props;
  for (const Json& r : rows)
    if (r.contains("properties"))
      for (const Json& p : r["properties"]) {
        std::string n = p["name"].get<std::string>();
        if (std::find(props.begin(), props.end(), n) == props.end()) props.push_back(n);
      }
  return props;
}

// A row's cell for property `p`: its status, with the mistake as the cell's title.
Json propertyCell(const Json& r, const std::string& p) {
  if (r.contains("properties"))
    for (const Json& q : r["properties"])
      if (q["name"] == p) {
        std::string s = q["status"].get<std::string>();
        return {{"class", s == "passed"   ? "pass"
                          : s == "failed" ? "fail"
                                          : "skip"},
                {"checked", true},
                {"title", q.value("mistake", std::string())},
                {"text", s == "passed"   ? "pass"
                         : s == "failed" ? "FAIL"
                                         : "-"}};
      }
  return {{"class", "skip"}};
}

Json pageRow(const Json& r, const std::vector<std::string>& props) {
  std::string name = r["submission"].get<std::string>();
  bool passed = r["passed"].get<bool>();
  Json cells = Json::array();
  for (const std::string& p : props) cells.push_back(propertyCell(r, p));
  return {{"class", passed ? "pass" : "fail"},
          {"submission", name},
          {"passed", passed ? "yes" : "no"},
          {"flip", number(r.value("flip", Json()), "{:.4f}")},
          {"psnr", number(r.value("psnr", Json()), "{:.2f}")},
          {"ssim", number(r.value("ssim", Json()), "{:.4f}")},
          {"failed", failedProperties(r)},
          {"error", r.value("error", std::string())},
          {"pictured", r.contains("flip")},
          {"scored", r.contains("score")},
          {"score", number(r.value("score", Json()), "{:g}")},
          {"max", number(r.value("max", Json()), "{:g}")},
          {"href", href(name)},
          {"cells", cells}};
}

}  // namespace

std::string failedProperties(const Json& row) {
  std::string out;
  if (row.contains("failed"))
    for (const Json& f : row["failed"]) {
      if (!out.empty()) out += ';';
      out += f.get<std::string>();
    }
  return out;
}

static bool scored(const std::vector<Json>& rows) {
  return !rows.empty() && rows.front().contains("score");
}

std::string gradesCsv(const std::vector<Json>& rows) {
  std::string out = "submission,passed,flip,psnr,ssim,failed_properties,error";
  out += scored(rows) ? ",score,max\n" : "\n";
  for (const Json& r : rows) {
    out += fmt::format(
        "{},{},{},{},{},{},{}", csvField(r["submission"].get<std::string>()),
        r["passed"].get<bool>() ? "yes" : "no", number(r.value("flip", Json()), "{:.4f}"),
        number(r.value("psnr", Json()), "{:.2f}"), number(r.value("ssim", Json()), "{:.4f}"),
        csvField(failedProperties(r)), csvField(r.value("error", std::string())));
    if (scored(rows))
      out += fmt::format(",{},{}", number(r["score"], "{:g}"), number(r["max"], "{:g}"));
    out += "\n";
  }
  return out;
}

Result<std::string> gradesPage(const GradeReportDesc& desc, const std::vector<Json>& rows) {
  std::vector<std::string> props = checkedProperties(rows);
  Json page = {{"reference", desc.reference},
               {"count", rows.size()},
               {"as", desc.as},
               {"size", desc.size},
               {"flip_max", fmt::format("{}", desc.flipMax)},
               {"properties", props},
               {"scored", scored(rows)},
               {"rows", Json::array()}};
  double sum = 0.0;
  for (const Json& r : rows) {
    page["rows"].push_back(pageRow(r, props));
    if (r.contains("score")) sum += r["score"].get<double>();
  }
  page["plots"] = classPlots(rows, desc.flipMax);
  if (scored(rows))
    page["totals"] = {{"mean", fmt::format("{:.2f}", sum / double(rows.size()))},
                      {"max", fmt::format("{:g}", rows.front()["max"].get<double>())},
                      {"sum", fmt::format("{:g}", sum)}};
  return renderTemplate(kGradeReportTemplate, page, "explain/grade_report.html");
}

}  // namespace shadelab
