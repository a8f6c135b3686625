// Every fuzz seed (fuzz/corpus/) and every input a fuzzer ever crashed on (tests/data/fuzz/),
// run through the fuzz targets' code: a regression test for each crash, under the sanitizers
// in the asan build.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "inputs.h"
#include "test_support.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

int replay(const std::string& target, bool (*run)(std::span<const uint8_t>)) {
  int files = 0;
  for (const std::string& dir :
       {test::sourcePath("fuzz/corpus/" + target), test::sourcePath("tests/data/fuzz/" + target)}) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::ifstream in(entry.path(), std::ios::binary);
      std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
      EXPECT_TRUE(run(bytes)) << entry.path();
      ++files;
    }
  }
  return files;
}

TEST(FuzzReplay, Obj) {
  EXPECT_GE(replay("obj", fuzz::objInput), 10);
}
TEST(FuzzReplay, Gltf) {
  EXPECT_GE(replay("gltf", fuzz::gltfInput), 3);
}
TEST(FuzzReplay, Image) {
  EXPECT_GE(replay("image", fuzz::imageInput), 8);
}
TEST(FuzzReplay, Shader) {
  EXPECT_GE(replay("shader", fuzz::shaderInput), 5);
}

TEST(FuzzReplay, Brdf) {
  EXPECT_GE(replay("brdf", fuzz::brdfInput), 5);
}

TEST(FuzzReplay, Scene) {
  EXPECT_GE(replay("scene", fuzz::sceneInput), 5);
}

// The invariants themselves: a broken mesh and a multi-line error are caught.
TEST(FuzzReplay, InvariantsCanFail) {
  Mesh mesh{.positions = {glm::vec3(0.0f)}, .indices = {0, 0, 1}};
  EXPECT_FALSE(fuzz::indicesInRange(mesh));
  Result<int> twoLines = makeError("a\nb");
  EXPECT_FALSE(fuzz::oneLine(twoLines));
}

}  // namespace
}  // namespace shadelab
