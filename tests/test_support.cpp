// The one test file compiled with the source folder's path (see the top CMakeLists.txt).
#include "test_support.h"

namespace shadelab::test {

std::string sourcePath(const std::string& relative) {
  return std::string(SHADELAB_SOURCE_DIR) + "/" + relative;
}

}  // namespace shadelab::test
