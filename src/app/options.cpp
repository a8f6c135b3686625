// Option checks shared by the commands.
#include <charconv>
#include <filesystem>
#include <string_view>

#include "app/app.h"
#include "base/file.h"

#include <fmt/format.h>

namespace shadelab {

namespace fs = std::filesystem;

Result<glm::ivec2> parseSize(const std::string& text) {
  glm::ivec2 size(0);
  size_t x = text.find('x');
  auto number = [](std::string_view s, int& out) {
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && s.size() <= 6 && ec == std::errc() && end == s.data() + s.size();
  };
  std::string_view all(text);
  if (x == std::string::npos || !number(all.substr(0, x), size.x) ||
      !number(all.substr(x + 1), size.y))
    return makeError("--size '{}': expected WIDTHxHEIGHT, e.g. 1280x720", text);
  if (size.x < 1 || size.y < 1 || size.x > 16384 || size.y > 16384)
    return makeError("--size '{}': each side must be 1 to 16384 pixels", text);
  return size;
}

Result<void> checkOutputFile(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    return makeError("-o {}: is a folder, expected a file name", path);
  fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    return makeError("-o {}: folder '{}' does not exist", path, parent.string());
  std::string ext = fileExtension(path);
  if (ext != "png" && ext != "ppm" && ext != "pgm")
    return makeError("-o {}: unknown image type '.{}', expected .png, .ppm or .pgm", path, ext);
  return {};
}

int exitCode(const Result<void>& result) {
  if (result) return 0;
  fmt::print(stderr, "shadelab: {}\n", result.error().message);
  return kExitUsage;
}

Result<void> checkRenderSettings(const std::string& size, float time, int msaa) {
  if (auto r = parseSize(size); !r) return r.error();
  if (!std::isfinite(time)) return makeError("--time: expected a finite number of seconds");
  if (msaa != 0 && (msaa < 1 || msaa > 16 || (msaa & (msaa - 1))))
    return makeError("--msaa {}: expected 1, 2, 4, 8 or 16 samples per pixel", msaa);
  return {};
}

}  // namespace shadelab
