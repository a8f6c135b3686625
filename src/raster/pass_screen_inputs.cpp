// The screen passes' inputs besides their buffers (raster/pass_screen.h): texture channels as
// their sampler settings say (a sampler object each), the volumes as 3D textures, the keys as
// Shadertoy's keyboard and the shader-toy extension's iKeyboard.
#include "raster/pass_screen.h"

namespace shadelab {

ScreenPasses::ChannelKey ScreenPasses::channelKey(const Scene& scene, const PassChannel& c) {
  ChannelSampler s = c.sampler.value_or(defaultSampler(c.kind));
  bool srgb = s.srgb < 0 ? scene.textures[size_t(c.index)].srgb : s.srgb == 1;
  return {c.index, s.vflip, srgb};
}

// A sampler object for Shadertoy's settings of one channel.
static SamplerName makeSampler(const ChannelSampler& s) {
  GLuint id = 0;
  glGenSamplers(1, &id);
  SamplerName sampler(id);
  using F = ChannelSampler::Filter;
  GLint wrap = s.wrap == ChannelSampler::Wrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  GLint mag = s.filter == F::Nearest ? GL_NEAREST : GL_LINEAR;
  GLint min = s.filter == F::Mipmap ? GL_LINEAR_MIPMAP_LINEAR : mag;
  glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, min);
  glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, mag);
  glSamplerParameteri(id, GL_TEXTURE_WRAP_S, wrap);
  glSamplerParameteri(id, GL_TEXTURE_WRAP_T, wrap);
  return sampler;
}

// Each texture channel's texture, as its sampler settings say (upright unless vflip is off:
// row 0 of the image, its top, at the top of the channel, as Shadertoy's); each channel's
// sampler object where it has settings; which passes are read mipmapped.
void ScreenPasses::prepareChannels(const Scene& scene) {
  channelTextures_.clear();
  samplers_.clear();
  mipmapped_.assign(scene.passes.size(), false);
  prepareVolumes(scene);
  for (const ScreenPass& pass : scene.passes) {
    std::array<SamplerName, 4>& samplers = samplers_.emplace_back();
    for (size_t k = 0; k < pass.channels.size() && k < 4; ++k) {
      const PassChannel& c = pass.channels[k];
      ChannelSampler s = c.sampler.value_or(defaultSampler(c.kind));
      if (c.kind == PassChannel::Kind::Volume && scene.volumes[size_t(c.index)].isFloat &&
          s.filter == ChannelSampler::Filter::Mipmap)
        s.filter = ChannelSampler::Filter::Linear;  // a float volume has no levels
      if (c.sampler) samplers[k] = makeSampler(s);
      if (c.kind == PassChannel::Kind::Pass && c.sampler &&
          s.filter == ChannelSampler::Filter::Mipmap)
        mipmapped_[size_t(c.index)] = true;
      if (c.kind != PassChannel::Kind::Texture) continue;
      ChannelKey key = channelKey(scene, c);
      if (channelTextures_.count(key)) continue;
      Image8 image = scene.textures[size_t(c.index)].image;
      if (std::get<1>(key)) flipVertical(image);
      channelTextures_.emplace(key, Texture2D::create({.image = &image, .srgb = std::get<2>(key)}));
    }
  }
}

// The volumes as 3D textures (8-bit or float, 1 to 4 channels), mipmapped, linear, repeated.
void ScreenPasses::prepareVolumes(const Scene& scene) {
  static constexpr GLenum kLayout[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
  static constexpr GLenum kBytes[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
  static constexpr GLenum kFloats[] = {GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F};
  volumes_.clear();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (const Volume& v : scene.volumes) {
    GLuint id = 0;
    glGenTextures(1, &id);
    volumes_.emplace_back(id);
    glBindTexture(GL_TEXTURE_3D, id);
    size_t c = size_t(v.channels - 1);
    glTexImage3D(GL_TEXTURE_3D, 0, GLint(v.isFloat ? kFloats[c] : kBytes[c]), v.width, v.height,
                 v.depth, 0, kLayout[c], v.isFloat ? GL_FLOAT : GL_UNSIGNED_BYTE, v.texels.data());
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER,
                    v.isFloat ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
      glTexParameteri(GL_TEXTURE_3D, wrap, GL_REPEAT);
    if (!v.isFloat) glGenerateMipmap(GL_TEXTURE_3D);
  }
  glBindTexture(GL_TEXTURE_3D, 0);
}

// The keyboard textures (R8, nearest) holding `keys`: rows from the bottom, as texelFetch counts.
void ScreenPasses::showKeys(const KeyRows& keys) {
  if (keyboard_.id() == 0) {
    Image8 none = Image8::create(kKeyCodes, kKeyRows, 1, 0);
    Texture2DDesc desc{.image = &none,
                       .srgb = false,
                       .mipmaps = false,
                       .anisotropy = 1.0f,
                       .nearest = true,
                       .wrap = GL_CLAMP_TO_EDGE};
    keyboardAll_ = Texture2D::create(desc);
    none.height = 3;
    none.pixels.resize(size_t(kKeyCodes * 3));
    keyboard_ = Texture2D::create(desc);
    keysShown_ = KeyRows();
  }
  if (keys == keysShown_) return;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  keyboardAll_.bind(0);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kKeyCodes, kKeyRows, GL_RED, GL_UNSIGNED_BYTE,
                  keys.texels.data());
  keyboard_.bind(0);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kKeyCodes, 3, GL_RED, GL_UNSIGNED_BYTE,
                  keys.texels.data());
  keysShown_ = keys;
}

}  // namespace shadelab
