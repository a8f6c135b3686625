// JUnit XML and Gradescope's results.json from grade's rows.
#include "explain/grade_outputs.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace shadelab {

using Json = nlohmann::ordered_json;

namespace {

// Text for an XML attribute: escaped, and without the control characters XML 1.0 forbids
// (a compiler's log may hold any byte).
std::string xml(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else if (c == '\n')
      out += "&#10;";
    else if (c < 0x20 && c != '\t')
      out += ' ';
    else
      out += char(c);
  }
  return out;
}

struct Case {
  std::string name, kind, message, detail;  // kind: "", "failure", "error" or "skipped"
};

std::vector<Case> cases(const Json& row, const GradeOutputDesc& d) {
  std::vector<Case> out;
  if (row.contains("error")) {
    out.push_back({"picture", "error", row["error"].get<std::string>(), ""});
    return out;
  }
  double flip = row.value("flip", 1.0);
  out.push_back(
      {"picture", flip <= d.flipMax ? "" : "failure",
       fmt::format("mean FLIP {:.4f} against the reference, the pass mark {}", flip, d.flipMax),
       ""});
  if (row.contains("properties"))
    for (const Json& p : row["properties"]) {
      std::string status = p["status"].get<std::string>();
      out.push_back({p["name"].get<std::string>(),
                     status == "passed"   ? ""
                     : status == "failed" ? "failure"
                                          : "skipped",
                     p.value("mistake", std::string()), p.value("where", std::string())});
    }
  return out;
}

std::string suite(const Json& row, const GradeOutputDesc& d) {
  std::string name = row["submission"].get<std::string>(), body;
  int failures = 0, errors = 0, skipped = 0;
  std::vector<Case> all = cases(row, d);
  for (const Case& c : all) {
    failures += c.kind == "failure", errors += c.kind == "error", skipped += c.kind == "skipped";
    body += fmt::format("    <testcase classname=\"{}\" name=\"{}\" time=\"0\"", xml(name),
                        xml(c.name));
    if (c.kind.empty()) {
      body += "/>\n";
      continue;
    }
    body += fmt::format(">\n      <{} message=\"{}\"", c.kind, xml(c.message));
    if (c.kind != "skipped")
      body +=
          fmt::format(" type=\"{}\"", c.name == "picture" && c.kind == "error" ? "grade" : "check");
    body += c.detail.empty() ? "/>\n" : fmt::format(">{}</{}>\n", xml(c.detail), c.kind);
    body += "    </testcase>\n";
  }
  std::string props;
  if (row.contains("score"))
    props = fmt::format(
        "    <properties>\n      <property name=\"score\" value=\"{}\"/>\n"
        "      <property name=\"max\" value=\"{}\"/>\n    </properties>\n",
        row["score"].get<double>(), row["max"].get<double>());
  return fmt::format(
      "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\" "
      "time=\"0\">\n{}{}  </testsuite>\n",
      xml(name), all.size(), failures, errors, skipped, props, body);
}

}  // namespace

std::string junitXml(const std::vector<Json>& rows, const GradeOutputDesc& d) {
  std::string suites;
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  for (const Json& row : rows) {
    suites += suite(row, d);
    for (const Case& c : cases(row, d)) {
      ++tests;
      failures += c.kind == "failure", errors += c.kind == "error", skipped += c.kind == "skipped";
    }
  }
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"shadelab grade {}\" "
      "tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\" "
      "time=\"{:.3f}\">\n{}</testsuites>\n",
      xml(d.reference), tests, failures, errors, skipped, d.seconds, suites);
}

std::string gradescopeJson(const Json& row, const GradeOutputDesc& d) {
  Json tests = Json::array();
  if (row.contains("items")) {
    for (const Json& i : row["items"])
      tests.push_back(
          {{"name", i["name"]},
           {"score", i["points"]},
           {"max_score", i["max"]},
           {"status", i["points"].get<double>() >= i["max"].get<double>() ? "passed" : "failed"},
           {"output", i["output"]},
           {"visibility", "visible"}});
  } else {
    for (const Case& c : cases(row, d))
      tests.push_back({{"name", c.name},
                       {"score", c.kind.empty() ? 1.0 : 0.0},
                       {"max_score", 1.0},
                       {"status", c.kind.empty() ? "passed" : "failed"},
                       {"output", c.detail.empty() ? c.message : c.message + "\n" + c.detail},
                       {"visibility", "visible"}});
  }
  double score = 0.0;
  for (const Json& t : tests) score += t["score"].get<double>();
  if (row.contains("score")) score = row["score"].get<double>();
  std::string output =
      row.contains("error")
          ? "The submission could not be graded: " + row["error"].get<std::string>()
          : fmt::format("Mean FLIP {:.4f} against the reference (the pass mark {}); {}.",
                        row.value("flip", 1.0), d.flipMax,
                        row["passed"].get<bool>() ? "passed" : "not passed");
  Json out = {{"score", score},
              {"execution_time", d.seconds},
              {"output", output},
              {"output_format", "text"},
              {"test_output_format", "text"},
              {"visibility", "visible"},
              {"stdout_visibility", "hidden"},
              {"tests", tests}};
  return out.dump(2) + "\n";
}

}  // namespace shadelab
