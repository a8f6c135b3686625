// shadelab: the command line (CLI11). Each command lives in its own cmd_*.cpp.
#include <CLI/CLI.hpp>
#include <optional>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "app/app.h"
#include "app/grade.h"
#include "app/viewer.h"

namespace {

constexpr const char* kMsaaHelp = "samples per pixel (1 = off)";
constexpr const char* kMsaaDefault = "4, or the driver's most where it has fewer";

// A software GL driver zero-fills every render target it allocates: 55 MB for a 1280x720 4x
// MSAA frame, and on a VM each fresh 4 KiB page costs a fault (docs/architecture.md). With
// transparent huge pages in `madvise` mode, glibc asks for them only when the tunable
// glibc.malloc.hugetlb=1 is set before the process starts — so we start once more with it.
// The image is the same; SHADELAB_NO_RELAUNCH=1 (or any GLIBC_TUNABLES) turns this off.
void relaunchWithHugePages(char** argv) {
  if (std::getenv("GLIBC_TUNABLES") || std::getenv("SHADELAB_NO_RELAUNCH")) return;
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode((std::istreambuf_iterator<char>(thp)), std::istreambuf_iterator<char>());
  if (mode.find("[madvise]") == std::string::npos) return;  // "always" needs no asking
  setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1);
  execv("/proc/self/exe", argv);
  unsetenv("GLIBC_TUNABLES");  // exec failed: go on as we are
}

using namespace shadelab;

// --set name=value, repeatable; one value each, so `render --set k=v diffuse` leaves the scene
// name alone.
void addSetOption(CLI::App* c, std::vector<std::string>& sets, const std::string& description) {
  c->add_option("--set", sets, description)
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

CLI::App* addRender(CLI::App& app, RenderOptions& render) {
  CLI::App* cmd =
      app.add_subcommand("render", "render a scene (or --all) to image files, headless");
  cmd->add_option("scene", render.scene, "scene name (see `shadelab list`)");
  cmd->add_flag("--all", render.all,
                "render every scene into the folder -o, plus contact-sheet.png");
  cmd->add_option("-o,--output", render.output,
                  "output .png/.ppm/.pgm file (a folder with --all); default <scene>.png");
  cmd->add_option("--size", render.size, "image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--time", render.time, "animation time in seconds")->capture_default_str();
  cmd->add_option("--frames", render.frames,
                  "draw this many frames in order (screen passes' feedback accumulates); -o "
                  "out_%04d.png writes each")
      ->capture_default_str();
  cmd->add_option("--fps", render.fps, "frames per second for --frames")->capture_default_str();
  cmd->add_option("--msaa", render.msaa, kMsaaHelp)->default_str(kMsaaDefault);
  addSetOption(cmd, render.sets, "set a parameter: --set name=value (repeatable)");
  cmd->add_option("--shader-dir", render.shaderDir,
                  "shader folder (default: found next to the binary)");
  cmd->add_flag("--gl-debug", render.glDebug, "debug context: print every OpenGL error");
  cmd->add_flag("--timings", render.timings, "print where the wall time goes, phase by phase");
  cmd->add_option("--watch", render.watch,
                  "FILE:LINE:EXPR: write the GLSL expression's value after that line of that "
                  "shader, computed by the driver, as a false-color map (its range printed; NaN "
                  "magenta, Inf orange) in place of the picture");
  cmd->add_flag("--nan-map", render.nanMap,
                "write the pixels whose color is NaN (magenta), infinite (orange) or negative "
                "(cyan) over the dimmed picture, and count them");
  cmd->add_flag("--strict", render.strict,
                "a custom shader's uniform or attribute that nothing feeds is an error (exit 2)");
  return cmd;
}

CLI::App* addView(CLI::App& app, ViewOptions& view, float& viewTime, CLI::Option** timeOption) {
  CLI::App* viewCmd = app.add_subcommand(
      "view",
      "open a scene in a window: orbit/fly camera, every parameter as a widget, live "
      "shader editing (needs a display)");
  viewCmd->add_option("scene", view.scene, "scene name (see `shadelab list`)")
      ->capture_default_str();
  viewCmd->add_option("--size", view.size, "window size WIDTHxHEIGHT")->capture_default_str();
  viewCmd->add_option("--msaa", view.msaa, kMsaaHelp)->default_str(kMsaaDefault);
  addSetOption(viewCmd, view.sets, "set a parameter: --set name=value (repeatable)");
  *timeOption = viewCmd->add_option("--time", viewTime, "fix the animation time, in seconds");
  viewCmd->add_option("--frames", view.frames,
                      "scripted: draw this many frames, then exit (0: until closed)");
  viewCmd->add_option("--watch", view.watch,
                      "FILE:LINE:EXPR: a GLSL expression's value (after that line of that shader, "
                      "computed by the driver) at each pixel probed with P");
  viewCmd->add_option("--screenshot", view.screenshot,
                      "scripted: write the last frame (without the panel) to this .png/.ppm");
  viewCmd->add_flag("--with-panel", view.withPanel,
                    "scripted: the screenshot shows the whole window, panel included");
  viewCmd->add_option("--shader-dir", view.shaderDir,
                      "shader folder (default: found next to the binary)");
  viewCmd->add_flag("--gl-debug", view.glDebug, "debug context: print every OpenGL error");
  viewCmd->add_flag("--reference", view.reference,
                    "open showing the live reference: the tracer refining the view (R: raster, "
                    "reference, FLIP map)");

  return viewCmd;
}

// trace and compare <scene> share these.
void addTraceFlags(CLI::App* c, TraceOptions& traceOptions) {
  c->add_option("--size", traceOptions.size, "image size WIDTHxHEIGHT")->capture_default_str();
  c->add_option("--time", traceOptions.time, "animation time in seconds")->capture_default_str();
  c->add_option("--spp", traceOptions.spp, "samples per pixel")->capture_default_str();
  c->add_option("--threads", traceOptions.threads, "threads (0: every core)");
  addSetOption(c, traceOptions.sets, "set a parameter: --set name=value (repeatable)");
  c->add_flag("--quiet", traceOptions.quiet, "no progress bar");
}

CLI::App* addTrace(CLI::App& app, TraceOptions& traceOptions) {
  CLI::App* traceCmd = app.add_subcommand(
      "trace",
      "render a scene with the CPU reference ray tracer (true reflections, refraction, "
      "optional shadows)");
  traceCmd->add_option("scene", traceOptions.scene, "scene name")->required();
  traceCmd->add_option("-o,--output", traceOptions.output,
                       "output image (default <scene>-trace.png)");
  addTraceFlags(traceCmd, traceOptions);

  return traceCmd;
}

CLI::App* addBench(CLI::App& app, BenchOptions& benchOptions) {
  CLI::App* benchCmd = app.add_subcommand(
      "bench",
      "frame times (median, spread), first frame, CPU time, draws, triangles, samples, "
      "memory, per scene");
  benchCmd->add_option("scenes", benchOptions.scenes, "scenes (default: all)");
  benchCmd->add_option("--size", benchOptions.size, "WIDTHxHEIGHT")->capture_default_str();
  benchCmd->add_option("--frames", benchOptions.frames, "frames timed per scene")
      ->capture_default_str();
  benchCmd->add_option("--msaa", benchOptions.msaa, kMsaaHelp)->default_str(kMsaaDefault);
  benchCmd->add_option("--time", benchOptions.time, "animation time of the first frame")
      ->capture_default_str();
  addSetOption(benchCmd, benchOptions.sets, "set a parameter where a scene has it");
  benchCmd->add_option("--shader-dir", benchOptions.shaderDir, "shader folder");
  benchCmd->add_flag("--json", benchOptions.json, "machine-readable output");
  benchCmd->add_flag(
      "--vs-raw", benchOptions.vsRaw,
      "also time raw GL (bench/raw_reference.cpp) on the scenes it covers "
      "(diffuse, scenegraph, phong, normalmap): the framework's overhead as a ratio");
  benchCmd->add_flag(
      "--vs-floor", benchOptions.vsFloor,
      "also time the floor program (bench/lower_bound.cpp: the cheapest plain GL program we could "
      "write for the same picture) on the scenes it covers: what the pipeline costs as a ratio");
  benchCmd->add_flag("--fur-sweep", benchOptions.furSweep,
                     "fur, culled and plain, at 8-60 shells and 0.5-1.5 times --size");
  benchCmd->add_flag("--passes", benchOptions.passes,
                     "also the time of each pass (shadows, clear, mirrors, opaque, sky, fur, "
                     "debug, resolve, post), each ended by glFinish, in frames of their own");

  return benchCmd;
}

CLI::App* addBenchTrace(CLI::App& bench, BenchTraceOptions& o) {
  CLI::App* c = bench.add_subcommand(
      "trace",
      "the reference tracer per scene: rays per second, camera, shadow and bounce rays apart "
      "(median of --runs traces, Embree's build timed apart)");
  c->add_option("scenes", o.scenes, "scenes (default: all)");
  c->add_option("--size", o.size, "WIDTHxHEIGHT")->capture_default_str();
  c->add_option("--spp", o.spp, "samples per pixel")->capture_default_str();
  c->add_option("--runs", o.runs, "traces per scene")->capture_default_str();
  c->add_option("--threads", o.threads, "threads (0: every core)");
  c->add_option("--time", o.time, "animation time")->capture_default_str();
  c->add_flag("--shadows", o.shadows, "shadow rays on in every scene");
  c->add_flag("--bvh", o.bvh, "the lab's own BVH (the web build's) in place of Embree");
  addSetOption(c, o.sets, "set a parameter where a scene has it");
  c->add_flag("--json", o.json, "machine-readable output");
  return c;
}

CLI::App* addGolf(CLI::App& app, std::string& output, int& size) {
  CLI::App* golf = app.add_subcommand(
      "golf", "the title slide's 229-byte 2D ray tracer: its exact output (ASCII PGM)");
  golf->add_option("-o,--output", output, "output .pgm (default: standard output)");
  golf->add_option("--size", size, "pixels a side (the slide: 80)")->capture_default_str();
  return golf;
}

CLI::App* addCompare(CLI::App& app, std::vector<std::string>& compareInputs,
                     TraceOptions& traceOptions) {
  CLI::App* compare =
      app.add_subcommand("compare",
                         "compare A.png B.png (or A.json B.json, rendered alike): FLIP (mean, "
                         "max), PSNR, SSIM and a FLIP heat map; compare <scene>: raster | trace | "
                         "FLIP side by side");
  compare->add_option("inputs", compareInputs, "two images, two scene files, or one scene")
      ->expected(1, 2)
      ->required();
  compare->add_option("-o,--output", traceOptions.output,
                      "heat map (two images) or side-by-side sheet (a scene)");
  compare->add_option("--shader-dir", traceOptions.shaderDir, "the rasterizer's shader folder");
  compare->add_flag("--json", traceOptions.json, "the numbers as one JSON object");
  compare->add_option("--fail-above", traceOptions.failAbove,
                      "exit 1 when FLIP's mean is above this (for grading scripts)");
  compare->add_flag("--trace", traceOptions.againstTrace,
                    "with one scene (name or file): the rasterizer against the tracer (the "
                    "default for one scene)");
  addTraceFlags(compare, traceOptions);

  return compare;
}

CLI::App* addProbe(CLI::App& app, ProbeOptions& o) {
  CLI::App* probe = app.add_subcommand(
      "probe",
      "what one pixel sees: the surface, each light's terms (N.L, 1/d^2, cone, shadow, diffuse, "
      "specular), the rasterizer's and the tracer's values there and FLIP");
  probe->add_option("scene", o.trace.scene, "scene name or file")->required();
  probe->add_option("--pixel", o.pixel, "X,Y: the pixel, 0,0 top left as `render` writes it")
      ->required();
  probe->add_option("--shader-dir", o.trace.shaderDir, "the rasterizer's shader folder");
  probe->add_flag("--json", o.trace.json, "one JSON object");
  probe->add_option("--watch", o.watch,
                    "FILE:LINE:EXPR: the GLSL expression's value at the pixel after that line "
                    "of that shader, computed by the driver");
  addTraceFlags(probe, o.trace);
  return probe;
}

CLI::App* addCheck(CLI::App& app, CheckOptions& o) {
  CLI::App* check = app.add_subcommand(
      "check",
      "run the physics the built-in shaders are held to against a shader in a technique's place: "
      "each property passes or names the mistake (exit 1 on a failed one)");
  check->add_option("shader", o.fragment, "the fragment shader (.frag)")->required();
  check->add_option(
      "--vertex", o.vertex,
      "its vertex shader (default: the lab's, which writes every dialect's varyings)");
  check->add_option("--as", o.as, "diffuse, phong, blinn-phong, normalmap, envmap or fur")
      ->required();
  check->add_option("--size", o.size, "each property's picture, pixels a side (default 64)");
  check->add_option("--images", o.images,
                    "a folder: write each property's pictures there (NAME.shader.png, "
                    "NAME.reference.png)");
  check->add_option("--shader-dir", o.shaderDir, "the built-in shaders (includes)");
  check->add_flag("--lecture", o.lecture,
                  "the lecture's properties alone: not the spots, suns and shadows the lab's "
                  "techniques add (the exercises)");
  check->add_flag("--json", o.json, "one JSON object");
  return check;
}

CLI::App* addGrade(CLI::App& app, GradeOptions& o) {
  CLI::App* grade = app.add_subcommand(
      "grade",
      "grade a class: each submission (a folder: a scene file, or a shader in the reference's "
      "--as technique) rendered as the reference, compared, checked, in a process of its own; "
      "report/index.html, grades.csv, grades.json");
  grade->add_option("reference", o.reference, "a built-in scene or a scene file")->required();
  grade->add_option("submissions", o.submissions, "the submissions' folders")->required();
  grade->add_option("--as", o.as,
                    "the technique a submission's shader replaces (and is checked as)");
  grade->add_option("-o,--output", o.output, "the report's folder")->required();
  grade->add_option("--size", o.size, "WxH, as the reference is rendered (default 320x180)");
  grade->add_option("--time", o.time, "seconds into the scene's animation");
  grade->add_option("--frames", o.frames,
                    "draw the reference and each submission this many frames in order, as "
                    "render --frames does (screen passes' feedback accumulating), and grade the "
                    "last (default 1)");
  grade->add_option("--fps", o.fps, "frames per second for --frames (default 60)");
  grade->add_option("--jobs", o.jobs, "submissions graded at once (default: one per core)");
  grade->add_option("--flip-max", o.flipMax, "the most mean FLIP that passes (default 0.05)");
  grade->add_option("--time-limit", o.timeLimit,
                    "seconds a submission may take before it is stopped (default 60)");
  grade->add_option("--memory", o.memoryMiB,
                    "MiB of address space a submission may take "
                    "(default 4096)");
  grade->add_flag("--trace", o.trace, "trace each submission's scene too: FLIP against the tracer");
  grade->add_option("--shader-dir", o.shaderDir, "the built-in shaders");
  grade->add_option("--worker", o.worker, "(internal) grade this one submission")->group("");
  return grade;
}

CLI::App* addList(CLI::App& app, std::string& scene, bool& verbose) {
  CLI::App* list = app.add_subcommand("list", "list the scenes and their parameters");
  list->add_option("scene", scene, "only this scene");
  list->add_flag("!--brief", verbose, "names and descriptions only");
  return list;
}

CLI::App* addNewShader(CLI::App& app, std::string& path, std::string& exercise) {
  CLI::App* newShader = app.add_subcommand(
      "new-shader", "write NAME.vert, NAME.frag and NAME.json: a commented starter for a shader");
  newShader->add_option("name", path, "the files' path without extension")->required();
  newShader->add_option(
      "--exercise", exercise,
      "diffuse, phong, normalmap, envmap or fur: a starter whose key lines (the lecture's) are "
      "TODOs; "
      "`check --as` fails until they are written");
  return newShader;
}

CLI::App* addInfo(CLI::App& app, std::string& path) {
  CLI::App* info = app.add_subcommand(
      "info", "what a model file (OBJ, glTF, GLB) holds, and its warnings, without rendering");
  info->add_option("model", path, "the model file")->required();
  return info;
}

CLI::App* addExport(CLI::App& app, ExportOptions& o) {
  CLI::App* exportCmd = app.add_subcommand(
      "export", "write a scene (built-in or a file) as a scene file that renders the same image");
  exportCmd->add_option("scene", o.scene, "a scene's name or a scene file")->required();
  exportCmd->add_option("-o,--output", o.output, "the scene file to write (.json)")->required();
  addSetOption(exportCmd, o.sets, "a Param's value to write: --set name=value");
  exportCmd->add_option("--time", o.time,
                        "seconds: the pose, for a scene whose motion a file cannot say");
  return exportCmd;
}

// Parses the command line: an exit code where it asked for help or is wrong, else nothing.
std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "shadelab: %s (see --help)\n", e.what());
    return kExitUsage;
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace shadelab;
  relaunchWithHugePages(argv);
  CLI::App app{"shadelab: a real-time shading lab (OpenGL 3.3 core, headless or in a window)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every command");

  bool verbose = true;
  std::string listScene;
  CLI::App* list = addList(app, listScene, verbose);

  RenderOptions render;
  CLI::App* cmd = addRender(app, render);

  ViewOptions view;
  float viewTime = 0.0f;
  CLI::Option* timeOption = nullptr;
  CLI::App* viewCmd = addView(app, view, viewTime, &timeOption);

  std::string golfOutput;
  int golfSize = 80;
  CLI::App* golf = addGolf(app, golfOutput, golfSize);

  TraceOptions traceOptions;
  CLI::App* traceCmd = addTrace(app, traceOptions);

  BenchOptions benchOptions;
  CLI::App* benchCmd = addBench(app, benchOptions);
  BenchTraceOptions benchTraceOptions;
  CLI::App* benchTraceCmd = addBenchTrace(*benchCmd, benchTraceOptions);

  std::string newShaderPath;
  std::string exercise;
  CLI::App* newShader = addNewShader(app, newShaderPath, exercise);

  std::vector<std::string> compareInputs;
  CLI::App* compare = addCompare(app, compareInputs, traceOptions);

  std::string infoPath;
  CLI::App* infoCmd = addInfo(app, infoPath);

  ExportOptions exportOptions;
  CLI::App* exportCmd = addExport(app, exportOptions);

  ProbeOptions probeOptions;
  probeOptions.trace.quiet = true;
  CLI::App* probeCmd = addProbe(app, probeOptions);

  CheckOptions checkOptions;
  CLI::App* checkCmd = addCheck(app, checkOptions);

  GradeOptions gradeOptions;
  CLI::App* gradeCmd = addGrade(app, gradeOptions);

  if (auto exit = parse(app, argc, argv)) return *exit;
  if (*checkCmd) return runCheck(checkOptions);
  if (*gradeCmd) return runGrade(gradeOptions);
  if (*list) return runList(listScene, verbose);
  if (*cmd) return runRender(render);
  if (*golf) return runGolf(golfOutput, golfSize);
  if (*newShader) return runNewShader(newShaderPath, exercise);
  if (*exportCmd) return runExport(exportOptions);
  if (*infoCmd) return runInfo(infoPath);
  if (*traceCmd) return runTrace(traceOptions);
  if (*probeCmd) return runProbe(probeOptions);
  if (*benchTraceCmd) return runBenchTrace(benchTraceOptions);
  if (*benchCmd) return runBench(benchOptions);
  if (*compare) return runCompare(compareInputs, traceOptions);
  if (*viewCmd) {
    if (*timeOption) view.time = viewTime;
    return runView(view);
  }
  return kExitUsage;
}
