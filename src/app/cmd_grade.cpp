// `shadelab grade REFERENCE SUBMISSIONS... [--as T] [--jobs N] -o report/`: renders the
// reference once, then grades each submission in a process of its own (grade_worker.cpp) under a
// time and a memory limit, --jobs at once, and writes the report: index.html (thumbnails, heat
// maps, the property table; sortable, opened from disk), grades.csv and grades.json.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.h"
#include "app/grade.h"
#include "app/progress.h"
#include "base/file.h"
#include "base/image_io.h"
#include "explain/grade_feedback.h"
#include "explain/grade_outputs.h"
#include "explain/grade_report.h"
#include "explain/grade_rubric.h"
#include "scene/material.h"
#include "scenefile/scene_file.h"

namespace shadelab {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// A worker: the child process grading one submission.
struct Worker {
  std::string folder, name;
  pid_t pid = -1;
  std::chrono::steady_clock::time_point started;
  Json row;
};

// Starts `shadelab grade --worker FOLDER ...` in a process group of its own, its output in
// <report>/<name>/log.txt, its address space limited.
pid_t spawn(const GradeOptions& o, const Worker& w) {
  std::vector<std::string> args = {"shadelab",   "grade",
                                   o.reference,  w.folder,
                                   "--worker",   w.folder,
                                   "-o",         o.output,
                                   "--size",     o.size,
                                   "--time",     fmt::format("{}", o.time),
                                   "--frames",   fmt::format("{}", o.frames),
                                   "--fps",      fmt::format("{}", o.fps),
                                   "--flip-max", fmt::format("{}", o.flipMax)};
  if (!o.as.empty()) args.insert(args.end(), {"--as", o.as});
  if (o.trace) args.push_back("--trace");
  if (!o.shaderDir.empty()) args.insert(args.end(), {"--shader-dir", o.shaderDir});
  std::string log = (fs::path(o.output) / w.name / "log.txt").string();
  pid_t pid = fork();
  if (pid != 0) return pid;
  setpgid(0, 0);
  rlimit memory{rlim_t(o.memoryMiB) << 20, rlim_t(o.memoryMiB) << 20};
  setrlimit(RLIMIT_AS, &memory);
  int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, 1);
    dup2(fd, 2);
    close(fd);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv("/proc/self/exe", argv.data());
  _exit(127);
}

std::string lastLine(const std::string& path) {
  auto text = readTextFile(path);
  if (!text) return "";
  std::string t = *text;
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  size_t nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// The row of a worker that ended: its result.json, or what became of it.
Json finished(const GradeOptions& o, const Worker& w, int status, bool killed) {
  std::string dir = (fs::path(o.output) / w.name).string();
  Json row = {{"submission", w.name}, {"passed", false}};
  if (killed) {
    row["error"] = fmt::format(
        "did not finish within {} s and was stopped: an endless loop in a shader, or work "
        "that never ends",
        o.timeLimit);
    return row;
  }
  if (WIFSIGNALED(status)) {
    row["error"] = fmt::format("crashed (signal {}: {}); its last words: {}", WTERMSIG(status),
                               strsignal(WTERMSIG(status)), lastLine(dir + "/log.txt"));
    return row;
  }
  auto text = readTextFile(dir + "/result.json");
  if (WEXITSTATUS(status) != 0 || !text) {
    row["error"] = fmt::format("exited with code {} without a grade: {}", WEXITSTATUS(status),
                               lastLine(dir + "/log.txt"));
    return row;
  }
  try {
    return Json::parse(*text);
  } catch (const std::exception&) {
    row["error"] = "wrote an unreadable result";
    return row;
  }
}

Result<void> checkGradeOptions(const GradeOptions& o) {
  if (o.submissions.empty()) return makeError("grade: expected at least one submission folder");
  if (!o.as.empty() && o.as != "brdf" && !parseTechnique(o.as))
    return makeError(
        "--as '{}': expected a technique (diffuse, phong, blinn-phong, normalmap, "
        "envmap, fur) or brdf",
        o.as);
  if (o.output.empty()) return makeError("grade: -o REPORT (a folder) is required");
  if (o.jobs < 0 || o.jobs > 256) return makeError("--jobs {}: expected 0 to 256", o.jobs);
  if (o.frames < 1 || o.frames > 100000)
    return makeError("--frames {}: expected 1 to 100000", o.frames);
  if (!(o.fps > 0.0f && o.fps <= 1000.0f))
    return makeError("--fps {}: expected more than 0, at most 1000", o.fps);
  if (o.timeLimit < 1 || o.timeLimit > 86400)
    return makeError("--time-limit {}: expected 1 to 86400 seconds", o.timeLimit);
  if (o.memoryMiB < 256) return makeError("--memory {}: expected at least 256 MiB", o.memoryMiB);
  if (!o.gradescope.empty() && o.submissions.size() != 1)
    return makeError(
        "--gradescope writes one submission's results.json: expected one folder, got {}",
        o.submissions.size());
  return {};
}

// A worker per submission folder (each named by its folder), and the report's folders made.
Result<std::vector<Worker>> submissionWorkers(const GradeOptions& o) {
  std::vector<Worker> workers;
  std::set<std::string> names;
  for (const std::string& s : o.submissions) {
    if (!fs::is_directory(s)) return makeError("{}: a submission is a folder", s);
    Worker w{.folder = fs::absolute(s).lexically_normal().string()};
    w.name = fs::path(w.folder).filename().string();
    if (w.name.empty() || w.name == "." || w.name == "..")
      return makeError("{}: a submission's folder needs a name", s);
    if (!names.insert(w.name).second)
      return makeError("{}: a second submission named '{}'", s, w.name);
    workers.push_back(std::move(w));
  }
  std::error_code ec;
  fs::create_directories(o.output, ec);
  if (ec) return makeError("{}: cannot make the report folder: {}", o.output, ec.message());
  for (const Worker& w : workers) {
    fs::path dir = fs::path(o.output) / w.name;
    fs::remove_all(dir, ec);
    fs::create_directories(dir, ec);
    if (ec) return makeError("{}: cannot make the folder: {}", dir.string(), ec.message());
  }
  return workers;
}

// The reference, once: what every submission is compared with (report/reference.png).
Result<void> renderReference(const GradeOptions& o, glm::ivec2 size, const std::string& shaderDir) {
  auto spec = openScene(o.reference);
  if (!spec) return spec.error();
  auto built = buildSceneWithSets(**spec, {}, o.time);
  if (!built) return built.error();
  auto reference = rasterizeFrames({.spec = spec->get(),
                                    .params = &built->params,
                                    .scene = built->scene,
                                    .time = o.time,
                                    .frames = o.frames,
                                    .fps = o.fps,
                                    .size = size,
                                    .shaderDir = shaderDir});
  if (!reference) return reference.error();
  return savePng(*reference, o.output + "/reference.png");
}

// Whether the worker has ended (its row then set), stopping it past the time limit.
bool reaped(const GradeOptions& o, Worker& w) {
  int status = 0;
  pid_t r = waitpid(w.pid, &status, WNOHANG);
  bool late = std::chrono::steady_clock::now() - w.started > std::chrono::seconds(o.timeLimit);
  if (r == 0 && !late) return false;
  if (r == 0) {  // past the limit: the whole group goes, and its shader with it
    kill(-w.pid, SIGKILL);
    waitpid(w.pid, &status, 0);
  }
  w.row = finished(o, w, status, r == 0);
  return true;
}

// Its line on stderr, as each submission ends.
void announce(const Worker& w) {
  fmt::print(stderr, "grade: {} {}\n", w.name,
             w.row.value("passed", false) ? "passed"
             : w.row.contains("error")    ? "error: " + w.row["error"].get<std::string>()
                                          : "failed " + failedProperties(w.row));
}

// Every worker run, `jobs` at once.
void runWorkers(const GradeOptions& o, std::vector<Worker>& workers, int jobs) {
  size_t next = 0, done = 0;
  std::vector<Worker*> running;
  Progress progress("grade", int(workers.size()));
  while (done < workers.size()) {
    progress.step(int(done));
    while (running.size() < size_t(jobs) && next < workers.size()) {
      Worker& w = workers[next++];
      w.started = std::chrono::steady_clock::now();
      w.pid = spawn(o, w);
      if (w.pid < 0) {
        w.row = {{"submission", w.name}, {"passed", false}, {"error", "could not start"}};
        ++done;
        continue;
      }
      running.push_back(&w);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (auto it = running.begin(); it != running.end();) {
      if (!reaped(o, **it)) {
        ++it;
        continue;
      }
      progress.done();  // the bar's line cleared for the submission's own
      announce(**it);
      ++done;
      it = running.erase(it);
    }
  }
  progress.done();
}

// Each submission's feedback.html, in its folder of the report.
Result<void> writeFeedback(const GradeOptions& o, const std::vector<Json>& rows) {
  for (const Json& row : rows) {
    std::string folder = (fs::path(o.output) / row["submission"].get<std::string>()).string();
    auto page = feedbackPage(row, {.flipMax = o.flipMax, .folder = folder});
    if (!page) return page.error();
    if (auto r = writeFileAtomic(folder + "/feedback.html", *page); !r) return r;
  }
  return {};
}

// --junit and --gradescope, each written whole.
Result<void> writeOutputs(const GradeOptions& o, const std::vector<Json>& rows, double seconds) {
  GradeOutputDesc desc{.reference = o.reference, .flipMax = o.flipMax, .seconds = seconds};
  if (!o.junit.empty())
    if (auto r = writeFileAtomic(o.junit, junitXml(rows, desc)); !r) return r;
  if (!o.gradescope.empty())
    if (auto r = writeFileAtomic(o.gradescope, gradescopeJson(rows.front(), desc)); !r) return r;
  return {};
}

// grades.json, grades.csv and index.html, each written whole.
Result<void> writeReport(const GradeOptions& o, const std::vector<Json>& rows, double seconds,
                         int jobs) {
  Json all = {{"reference", o.reference}, {"as", o.as},         {"size", o.size},
              {"flip_max", o.flipMax},    {"seconds", seconds}, {"jobs", jobs},
              {"submissions", rows}};
  auto page = gradesPage(
      {.reference = o.reference, .as = o.as, .size = o.size, .flipMax = o.flipMax}, rows);
  if (!page) return page.error();
  if (auto r = writeFileAtomic(o.output + "/grades.json", all.dump(2) + "\n"); !r) return r;
  if (auto r = writeFileAtomic(o.output + "/grades.csv", gradesCsv(rows)); !r) return r;
  return writeFileAtomic(o.output + "/index.html", *page);
}

Result<void> grade(const GradeOptions& o) {
  if (auto r = checkGradeOptions(o); !r) return r;
  auto workers = submissionWorkers(o);
  if (!workers) return workers.error();
  auto size = parseSize(o.size);
  if (!size) return size.error();
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  std::optional<Rubric> rubric;
  if (!o.rubric.empty()) {
    auto loaded = loadRubric(o.rubric);
    if (!loaded) return loaded.error();
    rubric = std::move(*loaded);
  }
  if (auto r = renderReference(o, *size, *shaderDir); !r) return r;
  int jobs = o.jobs > 0 ? o.jobs : std::max(1, int(std::thread::hardware_concurrency()));
  auto start = std::chrono::steady_clock::now();
  runWorkers(o, *workers, jobs);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<Json> rows;
  for (const Worker& w : *workers) rows.push_back(w.row);
  if (rubric)
    for (Json& row : rows) scoreRow(*rubric, row);
  if (auto r = writeReport(o, rows, seconds, jobs); !r) return r;
  if (auto r = writeOutputs(o, rows, seconds); !r) return r;
  if (auto r = writeFeedback(o, rows); !r) return r;
  size_t passed = std::count_if(rows.begin(), rows.end(),
                                [](const Json& r) { return r["passed"].get<bool>(); });
  fmt::print("{} of {} passed; {:.1f} s, {:.1f} submissions a minute ({} at once); {}/index.html\n",
             passed, rows.size(), seconds, double(rows.size()) / seconds * 60.0, jobs, o.output);
  return {};
}

}  // namespace

int runGrade(const GradeOptions& options) {
  if (!options.worker.empty()) return runGradeWorker(options);
  return exitCode(grade(options));
}

}  // namespace shadelab
