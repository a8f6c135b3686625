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
#include <set>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.h"
#include "app/grade.h"
#include "base/file.h"
#include "base/image_io.h"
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

std::string failedList(const Json& row) {
  std::string out;
  if (row.contains("failed"))
    for (const Json& f : row["failed"]) {
      if (!out.empty()) out += ';';
      out += f.get<std::string>();
    }
  return out;
}

std::string csv(const std::vector<Json>& rows) {
  std::string out = "submission,passed,flip,psnr,ssim,failed_properties,error\n";
  for (const Json& r : rows)
    out += fmt::format(
        "{},{},{},{},{},{},{}\n", csvField(r["submission"].get<std::string>()),
        r["passed"].get<bool>() ? "yes" : "no", number(r.value("flip", Json()), "{:.4f}"),
        number(r.value("psnr", Json()), "{:.2f}"), number(r.value("ssim", Json()), "{:.4f}"),
        csvField(failedList(r)), csvField(r.value("error", std::string())));
  return out;
}

std::string html(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Percent-encoded for a relative link (a folder's name may hold any character).
std::string href(std::string_view s) {
  std::string out;
  for (unsigned char c : s)
    out += std::isalnum(c) || std::strchr("-_.~", c) ? std::string(1, char(c))
                                                     : fmt::format("%{:02X}", c);
  return out;
}

std::string indexHtml(const GradeOptions& o, const std::vector<Json>& rows) {
  std::vector<std::string> props;  // every property any submission was checked on, in order
  for (const Json& r : rows)
    if (r.contains("properties"))
      for (const Json& p : r["properties"]) {
        std::string n = p["name"].get<std::string>();
        if (std::find(props.begin(), props.end(), n) == props.end()) props.push_back(n);
      }
  std::string out =
      fmt::format(R"(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>shadelab grades: {0}</title>
<style>
body {{ font: 14px system-ui, sans-serif; margin: 1.5em; }}
table {{ border-collapse: collapse; }}
th, td {{ border: 1px solid #ccc; padding: 4px 6px; vertical-align: top; }}
th {{ background: #eee; cursor: pointer; user-select: none; }}
img {{ width: 160px; image-rendering: pixelated; }}
.pass {{ background: #dfd; }} .fail {{ background: #fdd; }} .skip {{ color: #999; }}
.error {{ max-width: 28em; white-space: pre-wrap; }}
</style></head><body>
<h1>Grades: {0}</h1>
<p>{1} submissions against <code>{0}</code>{2} at {3}; a submission passes with mean FLIP at most
{4} and every property of <code>shadelab check</code>. Click a column's head to sort by it.</p>
<p>Reference:<br><img src="reference.png" alt="reference"></p>
<table id="grades"><thead><tr>
<th data-type="text">submission</th><th data-type="text">passed</th><th data-type="number">FLIP</th>
<th data-type="number">PSNR</th><th data-type="number">SSIM</th><th data-type="text">failed properties</th>
<th data-type="text">error</th><th>picture</th><th>heat map</th>)",
                  html(o.reference), rows.size(),
                  o.as.empty() ? std::string() : " as " + html(o.as), html(o.size), o.flipMax);
  for (const std::string& p : props) out += fmt::format("<th data-type=\"text\">{}</th>", html(p));
  out += "</tr></thead><tbody>\n";
  for (const Json& r : rows) {
    std::string name = r["submission"].get<std::string>();
    bool passed = r["passed"].get<bool>();
    bool pictured = r.contains("flip");
    out += fmt::format(
        "<tr class=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td class=\"error\">{}</td><td>{}</td><td>{}</td>",
        passed ? "pass" : "fail", html(name), passed ? "yes" : "no",
        number(r.value("flip", Json()), "{:.4f}"), number(r.value("psnr", Json()), "{:.2f}"),
        number(r.value("ssim", Json()), "{:.4f}"), html(failedList(r)),
        html(r.value("error", std::string())),
        pictured ? fmt::format("<img src=\"{}/render.png\" alt=\"{}\">", href(name), html(name))
                 : "",
        pictured ? fmt::format("<img src=\"{}/heat.png\" alt=\"heat map\">", href(name)) : "");
    for (const std::string& p : props) {
      std::string cell;
      if (r.contains("properties"))
        for (const Json& q : r["properties"])
          if (q["name"] == p) {
            std::string s = q["status"].get<std::string>();
            cell = fmt::format("<td class=\"{}\" title=\"{}\">{}</td>",
                               s == "passed"   ? "pass"
                               : s == "failed" ? "fail"
                                               : "skip",
                               html(q.value("mistake", std::string())),
                               s == "passed"   ? "pass"
                               : s == "failed" ? "FAIL"
                                               : "-");
          }
      out += cell.empty() ? "<td class=\"skip\"></td>" : cell;
    }
    out += "</tr>\n";
  }
  out += R"(</tbody></table>
<script>
// Sorting by a column: numbers as numbers (empty last), text as text; a second click reverses.
document.querySelectorAll('#grades th[data-type]').forEach((th, column) => {
  th.addEventListener('click', () => {
    const body = th.closest('table').tBodies[0];
    const up = th.dataset.order !== 'up';
    document.querySelectorAll('#grades th').forEach(h => delete h.dataset.order);
    th.dataset.order = up ? 'up' : 'down';
    const key = row => row.cells[column].textContent.trim();
    const rows = [...body.rows].sort((a, b) => {
      let x = key(a), y = key(b);
      if (th.dataset.type === 'number') {
        x = x === '' ? Infinity : parseFloat(x);
        y = y === '' ? Infinity : parseFloat(y);
        return up ? x - y : y - x;
      }
      return up ? x.localeCompare(y) : y.localeCompare(x);
    });
    rows.forEach(r => body.appendChild(r));
  });
});
</script>
</body></html>
)";
  return out;
}

Result<void> grade(const GradeOptions& o) {
  if (o.submissions.empty()) return makeError("grade: expected at least one submission folder");
  if (!o.as.empty() && !parseTechnique(o.as))
    return makeError(
        "--as '{}': expected a technique (diffuse, phong, blinn-phong, normalmap, "
        "envmap, fur)",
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
  auto size = parseSize(o.size);
  if (!size) return size.error();
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  std::error_code ec;
  fs::create_directories(o.output, ec);
  if (ec) return makeError("{}: cannot make the report folder: {}", o.output, ec.message());
  for (const Worker& w : workers) {
    fs::path dir = fs::path(o.output) / w.name;
    fs::remove_all(dir, ec);
    fs::create_directories(dir, ec);
    if (ec) return makeError("{}: cannot make the folder: {}", dir.string(), ec.message());
  }
  // The reference, once: what every submission is compared with.
  auto demo = openScene(o.reference);
  if (!demo) return demo.error();
  auto built = buildDemoWithSets(**demo, {}, o.time);
  if (!built) return built.error();
  auto reference = rasterizeFrames(**demo, built->params, built->scene, o.time, o.frames, o.fps,
                                   *size, *shaderDir);
  if (!reference) return reference.error();
  if (auto r = savePng(*reference, o.output + "/reference.png"); !r) return r.error();

  int jobs = o.jobs > 0 ? o.jobs : std::max(1, int(std::thread::hardware_concurrency()));
  auto start = std::chrono::steady_clock::now();
  size_t next = 0, done = 0;
  std::vector<Worker*> running;
  while (done < workers.size()) {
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
      Worker& w = **it;
      int status = 0;
      pid_t r = waitpid(w.pid, &status, WNOHANG);
      bool late = std::chrono::steady_clock::now() - w.started > std::chrono::seconds(o.timeLimit);
      if (r == 0 && !late) {
        ++it;
        continue;
      }
      if (r == 0) {  // past the limit: the whole group goes, and its shader with it
        kill(-w.pid, SIGKILL);
        waitpid(w.pid, &status, 0);
      }
      w.row = finished(o, w, status, r == 0);
      fmt::print(stderr, "grade: {} {}\n", w.name,
                 w.row.value("passed", false) ? "passed"
                 : w.row.contains("error")    ? "error: " + w.row["error"].get<std::string>()
                                              : "failed " + failedList(w.row));
      ++done;
      it = running.erase(it);
    }
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<Json> rows;
  for (const Worker& w : workers) rows.push_back(w.row);
  Json all = {{"reference", o.reference}, {"as", o.as},         {"size", o.size},
              {"flip_max", o.flipMax},    {"seconds", seconds}, {"jobs", jobs},
              {"submissions", rows}};
  if (auto r = writeFileAtomic(o.output + "/grades.json", all.dump(2) + "\n"); !r) return r;
  if (auto r = writeFileAtomic(o.output + "/grades.csv", csv(rows)); !r) return r;
  if (auto r = writeFileAtomic(o.output + "/index.html", indexHtml(o, rows)); !r) return r;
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
