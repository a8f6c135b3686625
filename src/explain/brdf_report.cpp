// The BRDF lab's report and `check --as brdf`'s properties, from its measurements.
#include "explain/brdf_report.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace shadelab {

namespace {

using Json = nlohmann::ordered_json;

const char* const kEstimator =
    "the midpoint rule over K x K cells of the half vector H in (t, phi), theta_h = (pi/2) t^2, "
    "crowded toward the mirror direction, L = reflect(-V, H), each cell weighted by the solid "
    "angle of L it stands for (4 V.H sin theta_h d theta_h d phi): albedo = (1/pi) sum of "
    "weight * pi f_r cos. K doubles from 16 until two refinements in a row change it by at most "
    "0.5 % in every channel (absolute 0.00005 below an albedo of 0.01), at most K = 512; "
    "\"error\" is the larger of the last two changes, \"converged\" whether it is within 0.5 %";

Json vec(const glm::vec3& v) {
  return Json::array({v.x, v.y, v.z});
}

Json pairJson(const DirectionPair& p) {
  return {{"L", vec(p.L)}, {"V", vec(p.V)}};
}

// A finite float for JSON (NaN and Inf have no JSON number).
Json number(float v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

PropertyResult judged(const char* name, const char* statement, bool holds, std::string mistake,
                      const WorstPair& worst, size_t compared, int off) {
  PropertyResult r{.name = name,
                   .statement = statement,
                   .status = holds ? PropertyStatus::Passed : PropertyStatus::Failed,
                   .compared = int(compared),
                   .off = off};
  if (!holds) r.mistake = std::move(mistake);
  if (worst.found) {
    r.where = fmt::format("worst at {}: {:.6g}", describePair(worst.at), worst.value);
    r.value = worst.value;
    r.worst = std::pair{worst.at.L, worst.at.V};
  }
  return r;
}

PropertyResult energy(const BrdfPhysics& p) {
  float theta = 0.0f, top = largestAlbedo(p, &theta);
  const AlbedoAngle* worst = nullptr;
  for (const AlbedoAngle& a : p.albedo)
    if (a.theta == theta) worst = &a;
  bool holds = top <= kBrdfEnergy, sure = worst && worst->converged;
  PropertyResult r{.name = "energy",
                   .statement =
                       "the directional albedo is at most 1 at every view angle and in "
                       "every channel: it reflects no more than it receives",
                   .status = holds  ? PropertyStatus::Passed
                             : sure ? PropertyStatus::Failed
                                    : PropertyStatus::NotJudged,
                   .compared = int(p.albedo.size())};
  for (const AlbedoAngle& a : p.albedo)
    r.off += std::max({a.rgb.x, a.rgb.y, a.rgb.z}) > kBrdfEnergy;
  if (!holds && sure)
    r.mistake = fmt::format(
        "it reflects {:.1f} % more light than it receives at {:g} degrees: "
        "a brdf's integral of f_r cos over the light's hemisphere must stay "
        "at most 1 (normalize the lobe, or split the energy between its terms)",
        (top - 1.0f) * 100.0f, theta);
  if (!holds && !sure)
    r.mistake = fmt::format(
        "the albedo at {:g} degrees ({:.4f}) did not converge to 0.5 % on a "
        "{}^2 grid (it changed by {:.2g}): the lobe is narrower than the "
        "finest grid resolves",
        theta, top, worst ? worst->grid : 0, worst ? worst->error : 0.0f);
  r.where = fmt::format("worst at V theta {:g} degrees in the xz-plane: albedo {:.4f}", theta, top);
  r.value = top;
  return r;
}

}  // namespace

std::vector<std::string> brdfPropertyNames() {
  return {"finite", "non-negative", "horizon", "reciprocal", "energy"};
}

float largestAlbedo(const BrdfPhysics& p, float* theta) {
  float top = 0.0f;
  bool any = false;
  for (const AlbedoAngle& a : p.albedo) {
    float m = std::max({a.rgb.x, a.rgb.y, a.rgb.z});
    if (any && !(m > top)) continue;
    any = true;
    top = m;
    if (theta) *theta = a.theta;
  }
  return top;
}

std::vector<PropertyResult> brdfProperties(const BrdfPhysics& p) {
  std::vector<PropertyResult> out;
  out.push_back(judged("finite",
                       "no NaN or Inf anywhere, L = V, L = N, V = N and grazing angles included",
                       p.nonfinite == 0,
                       fmt::format("it gives NaN or Inf for {} direction pairs: a division by a "
                                   "cosine or a length that is 0 there, or normalize(vec3(0))",
                                   p.nonfinite),
                       p.firstNonfinite, p.samples, p.nonfinite));
  out.push_back(judged("non-negative", "f_r >= 0 for every L and V above the horizon",
                       p.minimum.value >= kBrdfNegative,
                       "it gives negative light: a lobe's cosine left unclamped "
                       "(max(dot(R, V), 0.0)) or a term subtracted past 0",
                       p.minimum, p.pairs, p.negative));
  out.push_back(judged("horizon", "0 where L or V is below the horizon (N.L <= 0 or N.V <= 0)",
                       p.horizon.value <= kBrdfHorizon,
                       "it reflects light from below the surface, or toward a viewer below it: "
                       "return 0 where dot(N, L) or dot(N, V) is not positive",
                       p.horizon, p.belowPairs, p.fromBelow));
  out.push_back(judged("reciprocal",
                       "f_r(L, V) = f_r(V, L) to 1e-3 relative (Helmholtz reciprocity)",
                       p.reciprocity.value <= kBrdfReciprocity,
                       "swapping the light and the eye changes f_r: a cosine divided out of one "
                       "direction only, or a term that reads L and V differently",
                       p.reciprocity, p.pairs / 2, p.nonreciprocal));
  out.push_back(energy(p));
  return out;
}

std::string brdfReportJson(const BrdfPhysics& p, const std::string& file,
                           const std::vector<std::string>& params) {
  Json albedo = Json::array();
  for (const AlbedoAngle& a : p.albedo)
    albedo.push_back({{"theta", a.theta},
                      {"rgb", vec(a.rgb)},
                      {"error", a.error},
                      {"grid", a.grid},
                      {"converged", a.converged}});
  Json props = Json::array();
  for (const PropertyResult& r : brdfProperties(p)) {
    Json j = {{"name", r.name}, {"status", statusName(r.status)}, {"where", r.where}};
    if (!r.mistake.empty()) j["mistake"] = r.mistake;
    props.push_back(j);
  }
  Json out = {
      {"file", file},
      {"params", params},
      {"frame", {{"N", {0, 0, 1}}, {"X", {1, 0, 0}}, {"Y", {0, 1, 0}}, {"V", "in the xz-plane"}}},
      {"albedo", albedo},
      {"estimator", kEstimator},
      {"reciprocity",
       {{"max_rel", number(p.reciprocity.value)}, {"worst", pairJson(p.reciprocity.at)}}},
      {"min", number(p.minimum.value)},
      {"min_at", pairJson(p.minimum.at)},
      {"nonfinite", p.nonfinite},
      {"horizon", {{"max", number(p.horizon.value)}, {"worst", pairJson(p.horizon.at)}}},
      {"directions", p.directions},
      {"samples", p.samples},
      {"properties", props}};
  if (p.firstNonfinite.found) out["nonfinite_at"] = pairJson(p.firstNonfinite.at);
  return out.dump(2);
}

std::vector<std::string> describeBrdf(const BrdfPhysics& p) {
  std::vector<std::string> lines{"theta_v   albedo r   g        b        error"};
  for (const AlbedoAngle& a : p.albedo)
    lines.push_back(fmt::format("{:6g}    {:.4f}   {:.4f}   {:.4f}   {:.2g}{}", a.theta, a.rgb.x,
                                a.rgb.y, a.rgb.z, a.error, a.converged ? "" : " (not converged)"));
  for (const PropertyResult& r : brdfProperties(p)) {
    lines.push_back(fmt::format("{} {}: {}", r.status == PropertyStatus::Passed ? "pass" : "FAIL",
                                r.name, r.statement));
    if (!r.mistake.empty()) lines.push_back("     " + r.mistake);
    if (!r.where.empty()) lines.push_back("     " + r.where);
  }
  lines.push_back(fmt::format("{} evaluations by the driver", p.samples));
  return lines;
}

}  // namespace shadelab
