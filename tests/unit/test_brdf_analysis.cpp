// The BRDF lab's measurements (explain/brdf_analysis.h, brdf_report.h) on brdfs written in C++
// with their closed forms derived here: the albedo estimator and each property's teeth.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "explain/brdf_analysis.h"
#include "explain/brdf_report.h"

namespace shadelab {
namespace {

constexpr float kPi = 3.14159265358979f;

// A brdf f_r as the lab's value: pi f_r max(N.L, 0), as common/entry.glsl's brdf() returns it.
template <class F>
BrdfFunction lab(F fr) {
  return
      [fr](const std::vector<DirectionPair>& pairs, std::vector<glm::vec3>& out) -> Result<void> {
        out.clear();
        for (const DirectionPair& p : pairs)
          out.push_back(kPi * fr(p.L, p.V) * std::max(p.L.z, 0.0f));
        return {};
      };
}

bool above(const glm::vec3& L, const glm::vec3& V) {
  return L.z > 0.0f && V.z > 0.0f;
}

glm::vec3 lambert(const glm::vec3& L, const glm::vec3& V) {
  return above(L, V) ? glm::vec3(0.9f, 0.5f, 0.2f) / kPi : glm::vec3(0.0f);
}

// (n + 2) / (8 pi) (N.H)^n, the test data's normalized Blinn-Phong.
struct BlinnPhong {
  float n;
  glm::vec3 operator()(const glm::vec3& L, const glm::vec3& V) const {
    if (!above(L, V)) return glm::vec3(0.0f);
    glm::vec3 H = glm::normalize(L + V);
    return glm::vec3((n + 2.0f) / (8.0f * kPi) * std::pow(std::max(H.z, 0.0f), n));
  }
};

// Its albedo at V = N: with V = N, theta_h = theta_L / 2, and a = 2 pi (n + 2) / (8 pi) times
// the integral over theta of cos^n(theta / 2) cos(theta) sin(theta); with c = cos(theta / 2)
// that is 4 times the integral from 1/sqrt 2 to 1 of c^(n+1) (2 c^2 - 1) dc, so
// a = (n + 2) [2 c^(n+4) / (n + 4) - c^(n+2) / (n + 2)] from c = 1/sqrt 2 to 1.
double blinnPhongAlbedoAtNormal(double n) {
  auto primitive = [n](double c) {
    return 2.0 * std::pow(c, n + 4) / (n + 4) - std::pow(c, n + 2) / (n + 2);
  };
  return (n + 2) * (primitive(1.0) - primitive(1.0 / std::sqrt(2.0)));
}

PropertyResult property(const BrdfPhysics& p, const std::string& name) {
  for (const PropertyResult& r : brdfProperties(p))
    if (r.name == name) return r;
  ADD_FAILURE() << "no property " << name;
  return {};
}

BrdfPhysics analyzed(const BrdfFunction& f) {
  auto p = analyzeBrdf(f);
  EXPECT_TRUE(p) << p.error().message;
  return p ? *p : BrdfPhysics{};
}

// Catches a quadrature weight that is not the solid angle of L it stands for (a Jacobian
// dropped, V.H left out): the weights integrate cos(theta_L) over the hemisphere to pi, at
// normal and grazing views, and every L with a weight is above the horizon.
TEST(BrdfAnalysisTest, TheAlbedoWeightsAreSolidAnglesOfL) {
  for (float theta : {0.0f, 45.0f, 85.0f}) {
    AlbedoGrid g = albedoGrid(directionAt(theta, 0.0f), 256);
    double sum = 0.0;
    for (size_t i = 0; i < g.pairs.size(); ++i) {
      EXPECT_NEAR(glm::length(g.pairs[i].L), 1.0f, 1e-5f);
      if (g.weights[i] > 0.0f) {
        ASSERT_GT(g.pairs[i].L.z, 0.0f);
      }
      sum += g.weights[i] * std::max(g.pairs[i].L.z, 0.0f);
    }
    EXPECT_NEAR(sum / kPi, 1.0, 0.002) << theta;
  }
}

// Catches an estimator off by 1/pi, by the cosine or by a cell's solid angle: Lambert's albedo
// is its reflectance in every channel at every angle, to 0.5 %.
TEST(BrdfAnalysisTest, LambertsAlbedoIsItsReflectanceAtEveryAngle) {
  BrdfPhysics p = analyzed(lab(lambert));
  ASSERT_EQ(p.albedo.size(), 19u);
  for (const AlbedoAngle& a : p.albedo) {
    EXPECT_TRUE(a.converged) << a.theta;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(a.rgb[c] / lambert({0, 0, 1}, {0, 0, 1})[c] / kPi, 1.0, 0.005) << a.theta;
  }
  for (const PropertyResult& r : brdfProperties(p))
    EXPECT_EQ(r.status, PropertyStatus::Passed) << r.name << ": " << r.where;
}

// Catches an estimator that undersamples a lobe, or stops before it converges: the normalized
// Blinn-Phong's albedo at normal incidence equals its closed form, for broad and sharp lobes.
TEST(BrdfAnalysisTest, NormalizedBlinnPhongsAlbedoIsItsClosedForm) {
  for (float n : {10.0f, 50.0f, 400.0f, 10000.0f}) {
    BrdfAnalysisDesc desc;
    desc.albedoAngles = {0.0f};
    desc.directions = 16;
    auto p = analyzeBrdf(lab(BlinnPhong{n}), desc);
    ASSERT_TRUE(p) << p.error().message;
    EXPECT_TRUE(p->albedo[0].converged) << n;
    EXPECT_NEAR(p->albedo[0].rgb.x / blinnPhongAlbedoAtNormal(n), 1.0, 0.005) << n;
  }
}

// Catches Phong with the cosine divided out of one direction only: f_r = (R.V)^n / cos(L) is
// not f_r(V, L); and the pair named is one where the two differ.
TEST(BrdfAnalysisTest, ACosineDividedOutOfOneDirectionFailsReciprocal) {
  auto oneSided = [](const glm::vec3& L, const glm::vec3& V) {
    if (!above(L, V)) return glm::vec3(0.0f);
    glm::vec3 R = glm::reflect(-L, glm::vec3(0, 0, 1));
    return glm::vec3(std::pow(std::max(glm::dot(R, V), 0.0f), 8.0f) / (kPi * L.z));
  };
  BrdfPhysics p = analyzed(lab(oneSided));
  PropertyResult r = property(p, "reciprocal");
  EXPECT_EQ(r.status, PropertyStatus::Failed);
  const DirectionPair& at = p.reciprocity.at;
  EXPECT_GT(std::abs(oneSided(at.L, at.V).x - oneSided(at.V, at.L).x),
            1e-3f * oneSided(at.L, at.V).x);
  EXPECT_EQ(property(analyzed(lab(BlinnPhong{50})), "reciprocal").status, PropertyStatus::Passed);
}

// Catches a lobe's cosine left unclamped: negative light where R.V < 0.
TEST(BrdfAnalysisTest, AnUnclampedLobeFailsNonNegative) {
  auto unclamped = [](const glm::vec3& L, const glm::vec3& V) {
    if (!above(L, V)) return glm::vec3(0.0f);
    glm::vec3 R = glm::reflect(-L, glm::vec3(0, 0, 1));
    return glm::vec3(0.1f + 0.3f * glm::dot(R, V));
  };
  BrdfPhysics p = analyzed(lab(unclamped));
  EXPECT_EQ(property(p, "non-negative").status, PropertyStatus::Failed);
  EXPECT_LT(unclamped(p.minimum.at.L, p.minimum.at.V).x, 0.0f);
  EXPECT_LT(glm::dot(glm::reflect(-p.minimum.at.L, glm::vec3(0, 0, 1)), p.minimum.at.V), 0.0f);
}

// Catches normalize(vec3(0)) at L = V: NaN there, and the pair named is that one.
TEST(BrdfAnalysisTest, NormalizeOfZeroAtLEqualsVFailsFinite) {
  auto half = [](const glm::vec3& L, const glm::vec3& V) {
    if (!above(L, V)) return glm::vec3(0.0f);
    glm::vec3 d = L - V;
    return glm::vec3(0.2f + 0.1f * (d / std::sqrt(glm::dot(d, d))).x);
  };
  BrdfPhysics p = analyzed(lab(half));
  EXPECT_EQ(property(p, "finite").status, PropertyStatus::Failed);
  EXPECT_GE(p.nonfinite, p.directions);  // the whole diagonal
  EXPECT_EQ(p.firstNonfinite.at.L, p.firstNonfinite.at.V);
  EXPECT_EQ(property(analyzed(lab(lambert)), "finite").status, PropertyStatus::Passed);
}

// Catches a brdf that lights a viewer below the surface (V not checked), and one that reflects
// more than it receives.
TEST(BrdfAnalysisTest, LightFromBelowAndTooMuchLightFail) {
  auto anyV = [](const glm::vec3& L, const glm::vec3&) {
    return L.z > 0.0f ? glm::vec3(0.5f / kPi) : glm::vec3(0.0f);
  };
  BrdfPhysics p = analyzed(lab(anyV));
  EXPECT_EQ(property(p, "horizon").status, PropertyStatus::Failed);
  EXPECT_LT(p.horizon.at.V.z, 0.0f);
  EXPECT_EQ(property(p, "energy").status, PropertyStatus::Passed);
  auto twice = [](const glm::vec3& L, const glm::vec3& V) { return 2.0f * lambert(L, V); };
  BrdfPhysics q = analyzed(lab(twice));
  PropertyResult energy = property(q, "energy");
  EXPECT_EQ(energy.status, PropertyStatus::Failed);
  EXPECT_NEAR(*energy.value, 1.8f, 0.01f);  // the red channel: 2 x 0.9
  EXPECT_EQ(property(q, "horizon").status, PropertyStatus::Passed);
}

}  // namespace
}  // namespace shadelab
