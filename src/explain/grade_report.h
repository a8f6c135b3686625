// `grade`'s report (docs/explain.md, "Grading"): the rows the workers wrote (result.json) as
// grades.csv and as index.html, a page from the template that ships with the lab
// (explain/grade_report.html, compiled in).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "base/error.h"

namespace shadelab {

struct GradeReportDesc {
  std::string reference;  // the reference scene, as given
  std::string as;         // the technique a shader submission replaces ("" for none)
  std::string size;       // "320x180"
  float flipMax = 0.05f;  // the pass mark: mean FLIP at most this
};

// One line a submission: submission,passed,flip,psnr,ssim,failed_properties,error.
std::string gradesCsv(const std::vector<nlohmann::ordered_json>& rows);
// The page: the reference, a sortable table of the rows (their pictures, heat maps and every
// property any submission was checked on).
Result<std::string> gradesPage(const GradeReportDesc& desc,
                               const std::vector<nlohmann::ordered_json>& rows);
// A row's failed properties, joined by ';'.
std::string failedProperties(const nlohmann::ordered_json& row);
// The report template's text (explain/grade_report.html).
extern const char* const kGradeReportTemplate;

}  // namespace shadelab
