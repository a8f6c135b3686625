// Where a course keeps `grade`'s verdicts (docs/explain.md, "Where grades go"): JUnit XML, as CI
// systems read it (a testsuite a submission, a testcase a check), and Gradescope's autograder
// results.json for one submission, as its specification names the fields.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace shadelab {

struct GradeOutputDesc {
  std::string reference;  // the reference, as given
  float flipMax = 0.05f;  // the pass mark
  double seconds = 0.0;   // the whole grade's time
};

// <testsuites>: per submission a <testsuite> with testcases "picture" (FLIP against the pass
// mark; an <error> where the submission did not compile, crashed or timed out) and one per
// property (<failure> with its sentence, <skipped> where not judged); its score, with a rubric,
// as a <property>.
std::string junitXml(const std::vector<nlohmann::ordered_json>& rows, const GradeOutputDesc& desc);

// results.json for one row: "score", "output", "output_format", "visibility",
// "stdout_visibility", "execution_time" and "tests" ({"name", "score", "max_score", "status",
// "output", "visibility"}): the rubric's items where the row was scored, else a point a check.
std::string gradescopeJson(const nlohmann::ordered_json& row, const GradeOutputDesc& desc);

}  // namespace shadelab
