// `shadelab golf`: the title slide's 2D tracer; its exact output, or the scene at any size.
#include <cstdio>

#include <fmt/format.h>

#include "app/app.h"
#include "base/file.h"
#include "trace/golf.h"

namespace shadelab {

int runGolf(const std::string& output, int size) {
  if (size < 1 || size > 4096) {
    fmt::print(stderr, "shadelab: --size {}: expected 1 to 4096 pixels a side\n", size);
    return kExitUsage;
  }
  std::string pgm = golfPgm(size);
  if (output.empty() || output == "-") {
    std::fwrite(pgm.data(), 1, pgm.size(), stdout);  // as the slide's program prints it
    return 0;
  }
  if (auto r = writeFileAtomic(output, pgm); !r) {
    fmt::print(stderr, "shadelab: {}\n", r.error().message);
    return kExitUsage;
  }
  fmt::print("{}\n", output);
  return 0;
}

}  // namespace shadelab
