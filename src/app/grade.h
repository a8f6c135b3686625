// `shadelab grade` (docs/explain.md, "Grading"): a class's submissions against a reference,
// each in a process of its own; what the parent and the worker share.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

struct GradeOptions {
  std::string reference;                 // a built-in scene or a scene file
  std::vector<std::string> submissions;  // folders
  std::string as;                        // the technique a submission's shader replaces
  std::string output;                    // the report folder
  std::string size = "320x180";
  float time = 0.0f;
  int frames = 1;  // frames drawn in order, the last one graded (render --frames)
  float fps = 60.0f;
  int jobs = 0;           // workers at once; 0: one per core
  float flipMax = 0.05f;  // a submission passes at most this mean FLIP from the reference
  int timeLimit = 60;     // seconds a submission may take
  int memoryMiB = 4096;   // address space a submission's process may take
  bool trace = false;     // each submission's scene also traced: FLIP against the tracer
  std::string shaderDir;
  std::string rubric;      // points per property and FLIP (explain/grade_rubric.h)
  std::string junit;       // JUnit XML of every submission, written there
  std::string gradescope;  // Gradescope's results.json of the one submission, written there
  std::string worker;      // internal: grade this one submission (the parent's child process)
};

int runGrade(const GradeOptions& options);
// The child's part: grades options.worker into <output>/<its name>/result.json; exit 0 when that
// is written (whatever the grade), else the error on stderr and 2.
int runGradeWorker(const GradeOptions& options);

}  // namespace shadelab
