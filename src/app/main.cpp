// shadelab: the command line (CLI11): the commands' options (app/cli.h), parsed, and the chosen
// one run. Each command lives in its own cmd_*.cpp.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

#include "app/cli.h"

using namespace shadelab;
using namespace shadelab::cli;

namespace {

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

// Every command, in the order --help lists them.
void addCommands(CLI::App& app, Commands& c) {
  c.list = addList(app, c.listScene, c.verbose);
  c.renderCmd = addRender(app, c.render);
  c.viewCmd = addView(app, c.view, c.viewTime, &c.viewTimeOption);
  c.golfCmd = addGolf(app, c.golfOutput, c.golfSize);
  c.traceCmd = addTrace(app, c.trace);
  c.benchCmd = addBench(app, c.bench);
  c.benchTraceCmd = addBenchTrace(*c.benchCmd, c.benchTrace);
  c.newShaderCmd = addNewShader(app, c.newShaderPath, c.exercise);
  c.compareCmd = addCompare(app, c.compare);
  c.infoCmd = addInfo(app, c.infoPath);
  c.exportCmd = addExport(app, c.exportOptions);
  c.probe.traced.quiet = true;
  c.probeCmd = addProbe(app, c.probe);
  c.checkCmd = addCheck(app, c.check);
  c.brdfCmd = addBrdf(app, c.brdf);
  c.gradeCmd = addGrade(app, c.grade);
}

// The chosen command's exit code.
int runCommand(Commands& c) {
  if (*c.checkCmd) return runCheck(c.check);
  if (*c.brdfCmd) return runBrdf(c.brdf);
  if (*c.gradeCmd) return runGrade(c.grade);
  if (*c.list) return runList(c.listScene, c.verbose);
  if (*c.renderCmd) return runRender(c.render);
  if (*c.golfCmd) return runGolf(c.golfOutput, c.golfSize);
  if (*c.newShaderCmd) return runNewShader(c.newShaderPath, c.exercise);
  if (*c.exportCmd) return runExport(c.exportOptions);
  if (*c.infoCmd) return runInfo(c.infoPath);
  if (*c.traceCmd) return runTrace(c.trace);
  if (*c.probeCmd) return runProbe(c.probe);
  if (*c.benchTraceCmd) return runBenchTrace(c.benchTrace);
  if (*c.benchCmd) return runBench(c.bench);
  if (*c.compareCmd) return runCompare(c.compare);
  if (*c.viewCmd) {
    if (*c.viewTimeOption) c.view.time = c.viewTime;
    return runView(c.view);
  }
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  relaunchWithHugePages(argv);
  CLI::App app{"shadelab: a real-time shading lab (OpenGL 3.3 core, headless or in a window)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every command");
  Commands commands;
  addCommands(app, commands);
  if (auto exit = parse(app, argc, argv)) return *exit;
  return runCommand(commands);
}
