// libFuzzer: the shader preprocessor (#version, #include, #line). The input is split at NUL
// bytes into files: the first is s/main.frag, the others s/0.glsl, s/1.glsl, ... which it may
// include (also as "../s/0.glsl" and the like), in any nesting or cycle.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "gpu/shader_source.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::map<std::string, std::string> files;
  std::string input(reinterpret_cast<const char*>(data), size);
  size_t start = 0;
  for (int i = -1; start <= input.size() && i < 16; ++i) {
    size_t end = input.find('\0', start);
    if (end == std::string::npos) end = input.size();
    files[i < 0 ? "s/main.frag" : "s/" + std::to_string(i) + ".glsl"] =
        input.substr(start, end - start);
    start = end + 1;
  }
  shadelab::ShaderFiles memory{.exists = [&](const std::string& p) { return files.contains(p); },
                               .read = [&](const std::string& p) -> shadelab::Result<std::string> {
                                 auto it = files.find(p);
                                 if (it == files.end())
                                   return shadelab::makeError("{}: no such file", p);
                                 return it->second;
                               },
                               .identity = [](const std::string& p) { return p; }};
  auto source = shadelab::loadShaderSource("s", "main.frag", memory);
  if (source && source->text.size() > 4 * shadelab::kMaxShaderSourceBytes) __builtin_trap();
  return 0;
}
