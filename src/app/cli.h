// The command line's commands (CLI11): each command's options, added to the app by family, and
// the one the command line chose, run. Each command's work lives in its own cmd_*.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "app/app.h"
#include "app/grade.h"
#include "app/viewer.h"

namespace shadelab::cli {

inline constexpr const char* kMsaaHelp = "samples per pixel (1 = off)";
inline constexpr const char* kMsaaDefault = "4, or the driver's most where it has fewer";

// Every command's options, and the subcommand each is parsed by.
struct Commands {
  bool verbose = true;
  std::string listScene;
  RenderOptions render;
  ViewOptions view;
  float viewTime = 0.0f;
  CLI::Option* viewTimeOption = nullptr;
  std::string golfOutput;
  int golfSize = 80;
  TraceOptions trace;
  BenchOptions bench;
  BenchTraceOptions benchTrace;
  std::string newShaderPath, exercise;
  CompareOptions compare;
  std::string infoPath;
  ExportOptions exportOptions;
  ProbeOptions probe;
  CheckOptions check;
  BrdfOptions brdf;
  GradeOptions grade;
  CLI::App *list = nullptr, *renderCmd = nullptr, *viewCmd = nullptr, *golfCmd = nullptr,
           *traceCmd = nullptr, *benchCmd = nullptr, *benchTraceCmd = nullptr,
           *newShaderCmd = nullptr, *compareCmd = nullptr, *infoCmd = nullptr, *exportCmd = nullptr,
           *probeCmd = nullptr, *checkCmd = nullptr, *brdfCmd = nullptr, *gradeCmd = nullptr;
};

// --set name=value, repeatable; one value each, so `render --set k=v diffuse` leaves the scene
// name alone.
void addSetOption(CLI::App* c, std::vector<std::string>& sets, const std::string& description);
// The commands that draw, trace, time and compare scenes (cli_scene_commands.cpp); trace and
// compare <scene> (and probe) share the trace flags.
void addTraceFlags(CLI::App* c, TracedSceneOptions& traced);
CLI::App* addRender(CLI::App& app, RenderOptions& render);
CLI::App* addView(CLI::App& app, ViewOptions& view, float& viewTime, CLI::Option** timeOption);
CLI::App* addTrace(CLI::App& app, TraceOptions& traceOptions);
CLI::App* addBench(CLI::App& app, BenchOptions& benchOptions);
CLI::App* addBenchTrace(CLI::App& bench, BenchTraceOptions& o);
CLI::App* addGolf(CLI::App& app, std::string& output, int& size);
CLI::App* addCompare(CLI::App& app, CompareOptions& o);
// The commands that explain, check, grade, write and describe (cli_other_commands.cpp).
CLI::App* addProbe(CLI::App& app, ProbeOptions& o);
CLI::App* addCheck(CLI::App& app, CheckOptions& o);
CLI::App* addBrdf(CLI::App& app, BrdfOptions& o);
CLI::App* addGrade(CLI::App& app, GradeOptions& o);
CLI::App* addList(CLI::App& app, std::string& scene, bool& verbose);
CLI::App* addNewShader(CLI::App& app, std::string& path, std::string& exercise);
CLI::App* addInfo(CLI::App& app, std::string& path);
CLI::App* addExport(CLI::App& app, ExportOptions& o);

}  // namespace shadelab::cli
