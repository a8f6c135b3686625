// Slide 23's matrices, written as OpenTK builds them (row vectors), against our column-vector code.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "scene/camera.h"

namespace shadelab {
namespace {

// OpenTK's matrices are for row vectors (v' = v * M): the transposes of the column-vector ones.
// We write them out element by element, as OpenTK's source does, rather than via glm.
glm::mat4 rows(float m[4][4]) {
  glm::mat4 r;  // glm indexes [column][row]
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[j][i] = m[i][j];
  return r;
}

glm::mat4 openTkScale(float s) {
  float m[4][4] = {{s, 0, 0, 0}, {0, s, 0, 0}, {0, 0, s, 0}, {0, 0, 0, 1}};
  return rows(m);
}

glm::mat4 openTkTranslation(float x, float y, float z) {
  float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {x, y, z, 1}};  // translation in row 3
  return rows(m);
}

// Rotation about a unit axis by `a`, for row vectors: v * M rotates counter-clockwise.
glm::mat4 openTkAxisAngle(glm::vec3 n, float a) {
  float c = std::cos(a), s = std::sin(a), t = 1 - c;
  float m[4][4] = {{t * n.x * n.x + c, t * n.x * n.y + s * n.z, t * n.x * n.z - s * n.y, 0},
                   {t * n.x * n.y - s * n.z, t * n.y * n.y + c, t * n.y * n.z + s * n.x, 0},
                   {t * n.x * n.z + s * n.y, t * n.y * n.z - s * n.x, t * n.z * n.z + c, 0},
                   {0, 0, 0, 1}};
  return rows(m);
}

// Row vector times matrix, as OpenTK's Vector4.Transform does.
glm::vec4 rowTimes(glm::vec4 v, const glm::mat4& m) {
  return v * m;
}

void expectNear(const glm::mat4& a, const glm::mat4& b) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], 1e-5f) << "element [" << c << "][" << r << "]";
}

const float kAngle90 = 1.5707963f;

TEST(LectureMatrices, TeapotIsScaleThenSpin) {
  float a = 0.7f;
  glm::mat4 openTk = openTkScale(0.5f) * openTkAxisAngle({0, 1, 0}, a);
  // Column vectors: the same transform is Rotate * Scale (ARCHITECTURE.md).
  glm::mat4 ours = glm::rotate(glm::mat4(1.0f), a, glm::vec3(0, 1, 0)) *
                   glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
  expectNear(glm::transpose(openTk), ours);
  glm::vec4 p(1, 2, 3, 1);
  glm::vec4 viaRows = rowTimes(p, openTk), viaColumns = ours * p;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(viaRows[i], viaColumns[i], 1e-5f);
}

TEST(LectureMatrices, CameraEndsAt14_5AboveTheOrigin) {
  glm::mat4 tcamera = openTkTranslation(0, -14.5f, 0) * openTkAxisAngle({1, 0, 0}, kAngle90);
  glm::mat4 ours = glm::transpose(tcamera);  // world -> camera, column form
  // The camera sits where camera space's origin lands in world space.
  glm::vec3 eye = glm::vec3(glm::inverse(ours) * glm::vec4(0, 0, 0, 1));
  EXPECT_NEAR(eye.x, 0.0f, 1e-5f);
  EXPECT_NEAR(eye.y, 14.5f, 1e-5f);
  EXPECT_NEAR(eye.z, 0.0f, 1e-5f);
  // It looks straight down at the teapot, with world -z as its up.
  Camera camera{.eye = {0, 14.5f, 0}, .target = {0, 0, 0}, .up = {0, 0, -1}};
  expectNear(camera.view(), ours);
  glm::vec4 origin = ours * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(origin.z, -14.5f, 1e-5f);  // in front of a GL camera, which looks down -z
}

TEST(LectureMatrices, PerspectiveMatchesCreatePerspectiveFieldOfView) {
  // OpenTK: CreatePerspectiveFieldOfView(1.2f, 1.3f, .1f, 1000), written out (row-vector form).
  float fovy = 1.2f, aspect = 1.3f, n = 0.1f, f = 1000.0f;
  float ymax = n * std::tan(0.5f * fovy), xmax = ymax * aspect;
  float m[4][4] = {{2 * n / (2 * xmax), 0, 0, 0},
                   {0, 2 * n / (2 * ymax), 0, 0},
                   {0, 0, -(f + n) / (f - n), -1},
                   {0, 0, -2 * f * n / (f - n), 0}};
  Camera camera{.fovY = fovy, .near = n, .far = f};
  expectNear(glm::transpose(rows(m)), camera.projection(aspect));
}

}  // namespace
}  // namespace shadelab
