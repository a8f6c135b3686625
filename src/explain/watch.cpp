// --watch and --nan-map (explain/watch.h): the scene drawn into a linear target, one sample a
// pixel, with the watched program writing its value (then its component count) in place of its
// color.
#include "explain/watch.h"

#include <vector>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "base/color.h"
#include "explain/instrument.h"
#include "gpu/gl.h"
#include "raster/renderer.h"

namespace shadelab {

namespace {

Result<ImageF> renderLinear(const Scene& scene, glm::ivec2 size, const std::string& shaderDir,
                            std::optional<ShaderWatch> watch) {
  // WebGL2 without float color buffers draws the linear target in 8 bits (gpu/framebuffer.cpp):
  // no NaN, nothing below 0 or above 1 would come back.
  if (kGlEs && !hasGlExtension("GL_EXT_color_buffer_float") &&
      !hasGlExtension("GL_EXT_color_buffer_half_float"))
    return makeError(
        "--watch and the NaN map need a float color target (EXT_color_buffer_float), which "
        "this browser does not offer");
  auto renderer = Renderer::create({.shaderDir = shaderDir,
                                    .width = size.x,
                                    .height = size.y,
                                    .msaa = 1,
                                    .linearTarget = true,
                                    .instruments = watch ? std::vector{watchInstrument(*watch)}
                                                         : std::vector<ShaderInstrument>{}});
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(scene); !r) return r.error();
  renderer->render(scene);
  return renderer->readbackLinear();
}

glm::vec3 pixel(const ImageF& image, size_t i) {
  const float* p = &image.pixels[i * size_t(image.channels)];
  return {p[0], p[1], p[2]};
}

}  // namespace

Result<WatchMap> renderWatch(const Scene& scene, glm::ivec2 size, const std::string& shaderDir,
                             const ShaderWatch& watch) {
  ShaderWatch count = watch;
  count.pass = 1;
  auto values = renderLinear(scene, size, shaderDir, watch);
  if (!values) return values.error();
  auto counts = renderLinear(scene, size, shaderDir, count);
  if (!counts) return counts.error();
  WatchMap m{.width = size.x, .height = size.y};
  size_t n = size_t(size.x) * size_t(size.y);
  m.values.resize(n);
  m.components.resize(n);
  bool first = true;
  for (size_t i = 0; i < n; ++i) {
    m.values[i] = pixel(*values, i);
    float c = pixel(*counts, i).x;
    m.components[i] = c >= 0.5f && c <= 4.5f ? int(std::lround(c)) : 0;
    if (m.components[i] == 0) continue;
    ++m.reached;
    m.arity = std::max(m.arity, m.components[i]);
    glm::vec3 v = m.values[i];
    bool nan = false, inf = false;
    for (int k = 0; k < std::min(3, m.components[i]); ++k) {
      nan |= std::isnan(v[k]);
      inf |= std::isinf(v[k]);
    }
    m.nans += nan;
    m.infinities += inf && !nan;
    if (nan || inf) continue;
    ++m.finite;
    m.min = first ? v : glm::min(m.min, v);
    m.max = first ? v : glm::max(m.max, v);
    first = false;
  }
  return m;
}

Image8 watchImage(const WatchMap& m) {
  Image8 out = Image8::create(m.width, m.height, 3);
  auto ramp = [](float t) {  // dark blue, teal, yellow
    t = std::clamp(t, 0.0f, 1.0f);
    glm::vec3 a(0.07f, 0.05f, 0.35f), b(0.1f, 0.6f, 0.55f), c(0.98f, 0.9f, 0.15f);
    return t < 0.5f ? glm::mix(a, b, t * 2.0f) : glm::mix(b, c, t * 2.0f - 1.0f);
  };
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      size_t i = size_t(y) * size_t(m.width) + size_t(x);
      uint8_t* p = out.at(x, y);
      glm::vec3 v = m.values[i], color;
      int c = m.components[i];
      bool nan = false, inf = false;
      for (int k = 0; k < std::min(3, c); ++k) nan |= std::isnan(v[k]), inf |= std::isinf(v[k]);
      if (c == 0)
        color = ((x / 4 + y / 4) % 2) ? glm::vec3(0.25f) : glm::vec3(0.32f);
      else if (nan)
        color = {1.0f, 0.0f, 1.0f};
      else if (inf)
        color = {1.0f, 0.5f, 0.0f};
      else if (m.arity == 1)
        color = ramp(m.max.x > m.min.x ? (v.x - m.min.x) / (m.max.x - m.min.x) : 0.5f);
      else
        for (int k = 0; k < 3; ++k)
          color[k] =
              k < m.arity && m.max[k] > m.min[k] ? (v[k] - m.min[k]) / (m.max[k] - m.min[k]) : 0.0f;
      for (int k = 0; k < 3; ++k)
        p[k] = uint8_t(std::lround(std::clamp(color[k], 0.0f, 1.0f) * 255));
    }
  return out;
}

std::string watchSummary(const ShaderWatch& w, const WatchMap& m) {
  static const char* types[] = {"never ran", "float", "vec2", "vec3", "vec4 (x, y, z shown)"};
  std::string range;
  for (int k = 0; k < std::min(3, m.arity); ++k)
    range += fmt::format("{}{:.6g} .. {:.6g}", k ? ", " : "", m.min[k], m.max[k]);
  return fmt::format("{}:{}: {} ({}): {} over {} pixels; NaN {}, Inf {}", w.file, w.line,
                     w.expression, types[std::clamp(m.arity, 0, 4)],
                     m.finite ? range : std::string("no finite value"), m.reached, m.nans,
                     m.infinities);
}

Result<NanMap> renderNanMap(const Scene& scene, glm::ivec2 size, const std::string& shaderDir) {
  auto linear = renderLinear(scene, size, shaderDir, std::nullopt);
  if (!linear) return linear.error();
  NanMap m{.image = Image8::create(size.x, size.y, 3)};
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      glm::vec3 v = pixel(*linear, size_t(y) * size_t(size.x) + size_t(x));
      bool nan = std::isnan(v.x) || std::isnan(v.y) || std::isnan(v.z);
      bool inf = !nan && (std::isinf(v.x) || std::isinf(v.y) || std::isinf(v.z));
      bool negative = !nan && !inf && (v.x < 0.0f || v.y < 0.0f || v.z < 0.0f);
      m.nans += nan;
      m.infinities += inf;
      m.negatives += negative;
      glm::vec3 c =
          nan        ? glm::vec3(1, 0, 1)
          : inf      ? glm::vec3(1, 0.5f, 0)
          : negative ? glm::vec3(0, 1, 1)
                     : glm::vec3(0.35f * std::clamp((v.x + v.y + v.z) / 3.0f, 0.0f, 1.0f) + 0.1f);
      uint8_t* p = m.image.at(x, y);
      for (int k = 0; k < 3; ++k) p[k] = uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255));
    }
  return m;
}

void markWatched(NanMap& map, const WatchMap& w) {
  for (int y = 0; y < w.height; ++y)
    for (int x = 0; x < w.width; ++x) {
      size_t i = size_t(y) * size_t(w.width) + size_t(x);
      int c = std::min(3, w.components[i]);
      if (c == 0) continue;
      glm::vec3 v = w.values[i];
      bool nan = false, inf = false, negative = false;
      for (int k = 0; k < c; ++k) {
        nan |= std::isnan(v[k]);
        inf |= std::isinf(v[k]);
        negative |= v[k] < 0.0f;
      }
      uint8_t* p = map.image.at(x, y);
      auto set = [&](int r, int g, int b, int& count) {
        if (p[0] == r && p[1] == g && p[2] == b) return;  // the color is marked so already
        p[0] = uint8_t(r), p[1] = uint8_t(g), p[2] = uint8_t(b);
        ++count;
      };
      if (nan)
        set(255, 0, 255, map.nans);
      else if (inf)
        set(255, 128, 0, map.infinities);
      else if (negative)
        set(0, 255, 255, map.negatives);
    }
}

}  // namespace shadelab
