// The feedback page: the template's values from a submission's row and its report folder.
#include "explain/grade_feedback.h"

#include <filesystem>
#include <regex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/file.h"
#include "base/glsl_text.h"
#include "explain/page_template.h"

namespace shadelab {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// The lines around the first "FILE:LINE:" an error names, where the file can be read.
Json sourceAround(const std::string& message) {
  static const std::regex at(R"((/[^:\s]+):(\d+):)");
  std::smatch m;
  if (!std::regex_search(message, m, at)) return nullptr;
  auto text = readTextFile(m[1].str(), 1 << 20);
  if (!text) return nullptr;
  int line = std::stoi(m[2].str());
  std::vector<std::string> lines = splitLines(*text);
  Json out = {
      {"file", fs::path(m[1].str()).filename().string()}, {"line", line}, {"lines", Json::array()}};
  for (int n = std::max(1, line - 3); n <= std::min(int(lines.size()), line + 3); ++n)
    out["lines"].push_back(
        {{"number", fmt::format("{:4}", n)}, {"text", lines[size_t(n - 1)]}, {"at", n == line}});
  return out;
}

Json propertyEntries(const Json& row, const std::string& folder) {
  Json out = Json::array();
  if (!row.contains("properties")) return out;
  for (const Json& p : row["properties"]) {
    std::string status = p["status"].get<std::string>(), name = p["name"].get<std::string>();
    if (status == "passed") continue;
    Json e = {{"name", name},
              {"status", status == "failed" ? "does not hold" : "not judged"},
              {"kind", status == "failed" ? "fail" : "skip"},
              {"statement", p.value("holds", std::string())},
              {"mistake", p.value("mistake", std::string())},
              {"where", p.value("where", std::string())}};
    std::error_code ec;
    if (fs::exists(fs::path(folder) / "checks" / (name + ".shader.png"), ec)) e["pictures"] = true;
    out.push_back(e);
  }
  return out;
}

std::string verdict(const Json& row, float flipMax) {
  if (row.contains("error")) return "Not graded: it could not be drawn (below: why).";
  bool passed = row.value("passed", false);
  double flip = row.value("flip", 1.0);
  return fmt::format("{}: mean FLIP {:.4f} against the reference ({} the pass mark, {}), and {}.",
                     passed ? "Passed" : "Not passed", flip, flip <= flipMax ? "within" : "above",
                     flipMax,
                     row.contains("failed") && !row["failed"].empty()
                         ? fmt::format("{} propert{} do{} not hold", row["failed"].size(),
                                       row["failed"].size() == 1 ? "y" : "ies",
                                       row["failed"].size() == 1 ? "es" : "")
                         : "every property checked holds");
}

}  // namespace

Result<std::string> feedbackPage(const Json& row, const FeedbackDesc& d) {
  Json page = {{"submission", row["submission"]},
               {"class", row.value("passed", false) ? "pass" : "fail"},
               {"verdict", verdict(row, d.flipMax)},
               {"properties", propertyEntries(row, d.folder)}};
  page["failed_any"] = !page["properties"].empty();
  if (row.contains("score"))
    page["score"] = {{"points", fmt::format("{:g}", row["score"].get<double>())},
                     {"max", fmt::format("{:g}", row["max"].get<double>())},
                     {"items", row.value("items", Json::array())}};
  if (row.contains("error")) {
    std::string message = row["error"].get<std::string>();
    page["error"] = {{"message", message}, {"source", sourceAround(message)}};
  }
  if (row.contains("flip") && row["flip"].is_number())
    page["pictured"] = {{"flip", fmt::format("{:.4f}", row["flip"].get<double>())},
                        {"flip_max", fmt::format("{}", d.flipMax)}};
  if (row.contains("clip") && page.contains("pictured")) page["pictured"]["clip"] = row["clip"];
  if (row.contains("probe")) {
    std::string text;
    for (const Json& l : row["probe"]["lines"]) text += l.get<std::string>() + "\n";
    page["probe"] = {
        {"x", row["probe"]["pixel"][0]}, {"y", row["probe"]["pixel"][1]}, {"text", text}};
  }
  return renderTemplate(kFeedbackTemplate, page, "explain/feedback.html");
}

}  // namespace shadelab
