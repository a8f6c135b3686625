// The rubric: its file checked field by field, and a row's points from it.
#include "explain/grade_rubric.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/file.h"

namespace shadelab {

using Json = nlohmann::ordered_json;

namespace {

Result<double> points(const Json& v, const std::string& where) {
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0.0 ||
      v.get<double>() > 1e6)
    return makeError("{}: expected points, a number from 0 to 1000000", where);
  return v.get<double>();
}

Result<Rubric::PropertyPoints> propertyPoints(const std::string& name, const Json& v,
                                              const std::string& where) {
  Rubric::PropertyPoints p{.name = name};
  if (v.is_number()) {
    auto n = points(v, where);
    if (!n) return n.error();
    p.points = *n;
    return p;
  }
  if (!v.is_object() || !v.contains("points"))
    return makeError("{}: expected points, or {{\"points\": N, \"partial\": true}}", where);
  for (const auto& [key, value] : v.items())
    if (key != "points" && key != "partial")
      return makeError("{}.{}: unknown key (expected points, partial)", where, key);
  auto n = points(v["points"], where + ".points");
  if (!n) return n.error();
  p.points = *n;
  if (v.contains("partial")) {
    if (!v["partial"].is_boolean()) return makeError("{}.partial: expected true or false", where);
    p.partial = v["partial"].get<bool>();
  }
  return p;
}

Result<void> flipPoints(const Json& v, const std::string& where, Rubric& r) {
  if (!v.is_array())
    return makeError("{}: expected [{{\"below\": FLIP, \"points\": N}}, ...]", where);
  for (size_t i = 0; i < v.size(); ++i) {
    std::string at = fmt::format("{}[{}]", where, i);
    const Json& e = v[i];
    if (!e.is_object() || !e.contains("below") || !e.contains("points") || e.size() != 2)
      return makeError("{}: expected {{\"below\": FLIP, \"points\": N}}", at);
    if (!e["below"].is_number() || !(e["below"].get<double>() > 0.0) ||
        e["below"].get<double>() > 1.0)
      return makeError("{}.below: expected a mean FLIP above 0, at most 1", at);
    auto n = points(e["points"], at + ".points");
    if (!n) return n.error();
    r.flip.push_back({e["below"].get<double>(), *n});
  }
  std::sort(r.flip.begin(), r.flip.end(), [](auto& a, auto& b) { return a.below < b.below; });
  return {};
}

Result<void> rubricFields(const Json& j, const std::string& path, Rubric& r) {
  for (const auto& [key, value] : j.items()) {
    std::string where = path + ": " + key;
    if (key == "shadelab_rubric") {
      if (value != 1) return makeError("{}: expected 1 (the format's version)", where);
    } else if (key == "properties") {
      if (!value.is_object()) return makeError("{}: expected {{\"NAME\": points, ...}}", where);
      for (const auto& [name, v] : value.items()) {
        auto p = propertyPoints(name, v, where + "." + name);
        if (!p) return p.error();
        r.properties.push_back(*p);
      }
    } else if (key == "flip") {
      if (auto f = flipPoints(value, where, r); !f) return f.error();
    } else if (key == "submitted" || key == "cap") {
      auto n = points(value, where);
      if (!n) return n.error();
      (key == "cap" ? r.cap : r.submitted) = *n;
    } else if (key != "description") {
      return makeError(
          "{}: unknown key (expected shadelab_rubric, description, properties, flip, submitted, "
          "cap)",
          where);
    }
  }
  return {};
}

// A property's row entry, or null.
const Json* checked(const Json& row, const std::string& name) {
  if (row.contains("properties"))
    for (const Json& p : row["properties"])
      if (p["name"] == name) return &p;
  return nullptr;
}

Json propertyItem(const Rubric::PropertyPoints& p, const Json& row) {
  const Json* c = checked(row, p.name);
  std::string status = c ? (*c)["status"].get<std::string>() : "not checked";
  double got = status == "passed" ? p.points : 0.0;
  if (status == "failed" && p.partial && c->value("compared", 0) > 0) {
    double share = 1.0 - double(c->value("off", 0)) / double((*c)["compared"].get<int>());
    got = std::round(p.points * std::clamp(share, 0.0, 1.0) * 100.0) / 100.0;
  }
  std::string output = c ? c->value("mistake", std::string()) : "the property was not checked";
  if (status == "failed" && p.partial)
    output += fmt::format(" (partial: {} of {} within the tolerance)",
                          c->value("compared", 0) - c->value("off", 0), c->value("compared", 0));
  return {
      {"name", p.name}, {"points", got}, {"max", p.points}, {"status", status}, {"output", output}};
}

Json flipItem(const Rubric& r, const Json& row) {
  double top = 0.0, got = 0.0;
  for (const Rubric::FlipPoints& f : r.flip) top = std::max(top, f.points);
  bool measured = row.contains("flip") && row["flip"].is_number();
  double flip = measured ? row["flip"].get<double>() : 1.0;
  for (const Rubric::FlipPoints& f : r.flip)
    if (measured && flip <= f.below) got = std::max(got, f.points);
  std::string output = measured ? fmt::format("mean FLIP {:.4f} against the reference", flip)
                                : "no picture to compare";
  return {{"name", "flip"},
          {"points", got},
          {"max", top},
          {"status", got >= top && measured ? "passed" : "failed"},
          {"output", output}};
}

}  // namespace

double Rubric::max() const {
  double sum = submitted;
  for (const PropertyPoints& p : properties) sum += p.points;
  double top = 0.0;
  for (const FlipPoints& f : flip) top = std::max(top, f.points);
  return sum + top;
}

Result<Rubric> parseRubric(const std::string& text, const std::string& path) {
  Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return makeError("{}: not a JSON object (a rubric: docs/explain.md, \"Points\")", path);
  Rubric r;
  if (auto f = rubricFields(j, path, r); !f) return f.error();
  if (r.max() <= 0.0) return makeError("{}: the rubric gives no points", path);
  return r;
}

Result<Rubric> loadRubric(const std::string& path) {
  auto text = readTextFile(path, 1 << 20);
  if (!text) return text.error();
  return parseRubric(*text, path);
}

void scoreRow(const Rubric& rubric, Json& row) {
  Json items = Json::array();
  double score = 0.0;
  if (rubric.submitted > 0.0)
    items.push_back({{"name", "submitted"},
                     {"points", rubric.submitted},
                     {"max", rubric.submitted},
                     {"status", "passed"},
                     {"output", "handed in"}});
  if (!rubric.flip.empty()) items.push_back(flipItem(rubric, row));
  for (const Rubric::PropertyPoints& p : rubric.properties) items.push_back(propertyItem(p, row));
  for (const Json& i : items) score += i["points"].get<double>();
  if (row.contains("error") && rubric.cap >= 0.0) score = std::min(score, rubric.cap);
  row["score"] = std::round(score * 100.0) / 100.0;
  row["max"] = rubric.max();
  row["items"] = items;
}

}  // namespace shadelab
