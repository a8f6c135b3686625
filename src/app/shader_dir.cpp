// Finding the shader tree from any working directory.
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>

#include "app/app.h"

namespace shadelab {

namespace fs = std::filesystem;

namespace {

bool looksLikeShaderDir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "post.frag", ec);
}

fs::path executableDir() {
  char buffer[PATH_MAX];
  ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return {};
  return fs::path(std::string(buffer, size_t(n))).parent_path();
}

}  // namespace

Result<std::string> findShaderDir(const std::string& override) {
  if (!override.empty()) {
    if (!looksLikeShaderDir(override))
      return makeError("--shader-dir {}: not a shader folder (no post.frag in it)", override);
    return override;
  }
  if (const char* env = std::getenv("SHADELAB_SHADER_DIR"); env && *env) {
    if (!looksLikeShaderDir(env))
      return makeError("SHADELAB_SHADER_DIR={}: not a shader folder (no post.frag in it)", env);
    return std::string(env);
  }
  fs::path exe = executableDir();
  for (fs::path candidate : {exe / "shaders", exe / "../share/shadelab/shaders",
                             fs::path(SHADELAB_SOURCE_DIR) / "shaders"})
    if (looksLikeShaderDir(candidate)) return candidate.lexically_normal().string();
  return makeError(
      "cannot find the shaders folder (looked next to {} and in {}/shaders); pass --shader-dir",
      exe.string(), SHADELAB_SOURCE_DIR);
}

}  // namespace shadelab
