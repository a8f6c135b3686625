// Cube-map environments: GL's face convention both ways, the procedural sky, panoramas and the
// loaders' refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "base/color.h"
#include "base/image_io.h"
#include "base/pcg.h"
#include "scene/environment.h"
#include "test_support.h"

#include <stb_image_write.h>

namespace shadelab {
namespace {

glm::vec3 randomDirection(Pcg32& rng) {
  for (;;) {
    glm::vec3 d(rng.nextFloat() * 2 - 1, rng.nextFloat() * 2 - 1, rng.nextFloat() * 2 - 1);
    float l = glm::length(d);
    if (l > 0.1f && l <= 1.0f) return d / l;
  }
}

TEST(Environment, CubeCoordAndDirectionAreInverses) {
  Pcg32 rng(7);
  for (int i = 0; i < 1000; ++i) {
    glm::vec3 d = randomDirection(rng);
    CubeCoord c = cubeCoord(d);
    ASSERT_GE(c.s, 0.0f);
    ASSERT_LE(c.s, 1.0f);
    ASSERT_GE(c.t, 0.0f);
    ASSERT_LE(c.t, 1.0f);
    glm::vec3 back = glm::normalize(cubeDirection(c.face, c.s, c.t));
    EXPECT_LT(glm::distance(back, d), 1e-5f);
  }
}

// GL 3.3, table 8.18: face centers on the axes; the side faces' first row is up (+y), the +y
// face's first row is toward -z, and s grows to the right as the face is seen from outside the
// cube (so from inside, where a skybox is seen, each face reads mirrored).
TEST(Environment, FacesFollowGlsConvention) {
  const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    EXPECT_EQ(cubeDirection(f, 0.5f, 0.5f), axes[f]) << kCubeFaceNames[f];
    EXPECT_EQ(cubeCoord(axes[f]).face, f);
  }
  for (int f : {kPosX, kNegX, kPosZ, kNegZ}) EXPECT_GT(cubeDirection(f, 0.5f, 0.0f).y, 0.5f);
  EXPECT_LT(cubeDirection(kPosY, 0.5f, 0.0f).z, -0.5f);
  EXPECT_GT(cubeDirection(kNegY, 0.5f, 0.0f).z, 0.5f);
  // The -z face seen from outside (from -z, looking toward +z): its right is -x.
  EXPECT_LT(cubeDirection(kNegZ, 1.0f, 0.5f).x, -0.5f);
  EXPECT_LT(cubeDirection(kPosX, 1.0f, 0.5f).z, -0.5f);
}

TEST(Environment, FlatCubeSamplesToItsFaceColors) {
  std::array<glm::vec3, 6> colors;
  for (int f = 0; f < 6; ++f) colors[size_t(f)] = glm::vec3(float(f), 1.0f, 2.0f);
  Environment env = createFlatCube(colors);
  env.intensity = 2.0f;
  EXPECT_EQ(sampleEnvironment(env, {0.2f, -0.9f, 0.1f}), 2.0f * colors[kNegY]);
  EXPECT_EQ(sampleEnvironment(env, {0.0f, 0.1f, 0.8f}), 2.0f * colors[kPosZ]);
  EXPECT_EQ(sampleEnvironment(Environment{}, {0, 1, 0}), glm::vec3(0.0f));
}

TEST(Environment, SkyHasSunZenithHorizonAndGround) {
  SkyDesc desc{.size = 64};
  Environment sky = createSky(desc);
  EXPECT_EQ(sky.size(), 64);
  glm::vec3 sun = glm::normalize(desc.sunDirection);
  glm::vec3 atSun = sampleEnvironment(sky, sun);
  glm::vec3 zenith = sampleEnvironment(sky, {0, 1, 0});
  glm::vec3 horizon = sampleEnvironment(sky, {1, 0.02f, 0});
  glm::vec3 ground = sampleEnvironment(sky, {0.1f, -1, 0.2f});
  EXPECT_GT(atSun.x, 20.0f) << "the sun is an HDR disc";
  EXPECT_GT(zenith.z, zenith.x) << "the zenith is blue";
  EXPECT_GT(horizon.x, zenith.x) << "the horizon is paler";
  EXPECT_LT(ground.x + ground.y + ground.z, horizon.x + horizon.y + horizon.z);
  // Away from the sun, no texel is sun-bright.
  for (int f = 0; f < 6; ++f)
    for (int y = 0; y < 64; y += 7)
      for (int x = 0; x < 64; x += 7) {
        glm::vec3 d = glm::normalize(cubeDirection(f, (x + 0.5f) / 64, (y + 0.5f) / 64));
        if (glm::dot(d, sun) < 0.9f) {
          ASSERT_LT(sky.faces[size_t(f)].at(x, y)[0], 2.0f);
        }
      }
}

// A panorama whose every pixel stores its own direction (as 0.5 d + 0.5): converted to a cube,
// each direction samples back to itself.
ImageF directionPanorama(int width, int height) {
  const float pi = std::numbers::pi_v<float>;
  ImageF image = ImageF::create(width, height, 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float theta = (y + 0.5f) / height * pi, phi = ((x + 0.5f) / width - 0.5f) * 2.0f * pi;
      glm::vec3 d(std::sin(theta) * std::sin(phi), std::cos(theta),
                  -std::sin(theta) * std::cos(phi));
      for (int c = 0; c < 3; ++c) image.at(x, y)[c] = 0.5f * d[c] + 0.5f;
    }
  return image;
}

TEST(Environment, EquirectangularPanoramaMapsOntoTheCube) {
  Environment env = cubeFromEquirect(directionPanorama(512, 256), 64, "test");
  Pcg32 rng(3);
  for (int i = 0; i < 500; ++i) {
    glm::vec3 d = randomDirection(rng);
    if (std::abs(d.y) > 0.9f || (d.z > 0.0f && std::abs(d.x) < 0.05f)) continue;  // poles, seam
    glm::vec3 got = sampleEnvironment(env, d) * 2.0f - 1.0f;
    EXPECT_LT(glm::distance(got, d), 0.03f) << d.x << " " << d.y << " " << d.z;
  }
  // The center column looks down -z; a quarter to the right is +x.
  EXPECT_LT(glm::distance(sampleEnvironment(env, {0, 0, -1}) * 2.0f - 1.0f, {0, 0, -1}), 0.03f);
}

class EnvironmentFiles : public ::testing::Test {
 protected:
  void writeHdr(const std::string& name, const ImageF& image) {
    ASSERT_TRUE(
        stbi_write_hdr(dir.path(name).c_str(), image.width, image.height, 3, image.pixels.data()));
  }
  void writePng(const std::string& name, int w, int h, uint8_t value) {
    ASSERT_TRUE(savePng(Image8::create(w, h, 3, value), dir.path(name)));
  }
  std::string error(const std::string& spec) {
    auto env = loadEnvironment(spec);
    EXPECT_FALSE(env);
    return env ? std::string() : env.error().message;
  }
  test::TempDir dir;
};

TEST_F(EnvironmentFiles, LoadsAnHdrPanorama) {
  ImageF pano = directionPanorama(128, 64);
  for (float& v : pano.pixels) v *= 10.0f;  // beyond 8 bits: HDR survives
  writeHdr("sky.hdr", pano);
  auto env = loadEnvironment(dir.path("sky.hdr"));
  ASSERT_TRUE(env) << env.error().message;
  EXPECT_EQ(env->size(), 32);
  glm::vec3 up = sampleEnvironment(*env, {0, 1, 0});
  EXPECT_NEAR(up.y, 10.0f, 0.5f);
}

TEST_F(EnvironmentFiles, LoadsSixFacesByPattern) {
  for (int f = 0; f < 6; ++f)
    writePng(std::string("sky_") + kCubeFaceNames[f] + ".png", 8, 8, uint8_t(40 * f));
  auto env = loadEnvironment(dir.path("sky_*.png"));
  ASSERT_TRUE(env) << env.error().message;
  EXPECT_EQ(env->size(), 8);
  EXPECT_FLOAT_EQ(env->faces[kNegZ].at(3, 3)[0], srgb8ToLinear(200));  // decoded from sRGB
}

TEST_F(EnvironmentFiles, RefusesWhatIsNotASky) {
  writePng("wide.png", 30, 10, 100);
  EXPECT_NE(error(dir.path("wide.png")).find("expected a 2:1 equirectangular panorama"),
            std::string::npos);
  EXPECT_NE(error(dir.path("missing.hdr")).find("missing.hdr"), std::string::npos);

  for (int f = 0; f < 6; ++f)
    writePng(std::string("a_") + kCubeFaceNames[f] + ".png", 8, f == kPosZ ? 4 : 8, 0);
  EXPECT_NE(error(dir.path("a_*.png")).find("a_pz.png: cube face is 8x4; expected a square"),
            std::string::npos);
  for (int f = 0; f < 6; ++f)
    writePng(std::string("b_") + kCubeFaceNames[f] + ".png", f == kNegY ? 16 : 8,
             f == kNegY ? 16 : 8, 0);
  EXPECT_NE(error(dir.path("b_*.png"))
                .find("b_ny.png: cube face is 16 px a side; the px face "
                      "is 8"),
            std::string::npos);
  for (int f = 0; f < 5; ++f) writePng(std::string("c_") + kCubeFaceNames[f] + ".png", 8, 8, 0);
  EXPECT_NE(error(dir.path("c_*.png")).find("c_nz.png"), std::string::npos);
}

}  // namespace
}  // namespace shadelab
