// A pass's channels: a source, and how it is sampled (scenefile/pass_channels.h).
#include "scenefile/pass_channels.h"

#include "scenefile/document.h"

namespace shadelab::scene_file {

namespace {

constexpr const char* kFilters[] = {"nearest", "linear", "mipmap"};
constexpr const char* kWraps[] = {"clamp", "repeat"};

Result<PassChannel> channelSource(const JsonValue& v, const ChannelNames& names) {
  auto what = v.string();
  if (!what) return what.error();
  if (*what == "scene") return PassChannel{.kind = PassChannel::Kind::Scene};
  if (*what == "scene.depth") return PassChannel{.kind = PassChannel::Kind::SceneDepth};
  if (*what == "environment") return PassChannel{.kind = PassChannel::Kind::Environment};
  if (*what == "keyboard") return PassChannel{.kind = PassChannel::Kind::Keyboard};
  if (auto it = names.passes.find(*what); it != names.passes.end())
    return PassChannel{.kind = PassChannel::Kind::Pass, .index = it->second};
  if (auto it = names.textures.find(*what); it != names.textures.end())
    return PassChannel{.kind = PassChannel::Kind::Texture, .index = it->second};
  if (auto it = names.volumes.find(*what); it != names.volumes.end())
    return PassChannel{.kind = PassChannel::Kind::Volume, .index = it->second};
  return v.fail(
      "no pass, texture or volume named \"{}\" (or \"scene\", \"scene.depth\", \"environment\", "
      "\"keyboard\")",
      printable(*what));
}

// The index of `v`'s string among `names`.
Result<int> among(const JsonValue& v, std::span<const char* const> names) {
  auto text = v.string();
  if (!text) return text.error();
  for (size_t i = 0; i < names.size(); ++i)
    if (*text == names[i]) return int(i);
  std::string list;
  for (const char* n : names) list += fmt::format("{}\"{}\"", list.empty() ? "" : " or ", n);
  return v.fail("\"{}\": expected {}", printable(*text), list);
}

}  // namespace

Result<PassChannel> passChannel(const JsonValue& v, const ChannelNames& names) {
  if (!v.isObject()) return channelSource(v, names);
  if (auto r = v.checkObject({"source", "filter", "wrap", "vflip", "srgb"}); !r) return r.error();
  if (!v.has("source")) return v.fail("a channel object names its \"source\"");
  auto channel = channelSource(v.at("source"), names);
  if (!channel) return channel.error();
  ChannelSampler s = defaultSampler(channel->kind);
  if (v.has("filter")) {
    auto f = among(v.at("filter"), kFilters);
    if (!f) return f.error();
    s.filter = ChannelSampler::Filter(*f);
  }
  if (v.has("wrap")) {
    auto w = among(v.at("wrap"), kWraps);
    if (!w) return w.error();
    s.wrap = ChannelSampler::Wrap(*w);
  }
  if (auto r = field(v, "vflip", s.vflip); !r) return r.error();
  if (v.has("srgb")) {
    auto srgb = v.at("srgb").boolean();
    if (!srgb) return srgb.error();
    s.srgb = *srgb ? 1 : 0;
  }
  channel->sampler = s;
  return channel;
}

OrderedJson passChannelJson(const PassChannel& c, const std::string& source) {
  if (!c.sampler) return source;
  ChannelSampler d = defaultSampler(c.kind), s = *c.sampler;
  OrderedJson out = {{"source", source}};
  if (s.filter != d.filter) out["filter"] = kFilters[int(s.filter)];
  if (s.wrap != d.wrap) out["wrap"] = kWraps[int(s.wrap)];
  if (s.vflip != d.vflip) out["vflip"] = s.vflip;
  if (s.srgb >= 0) out["srgb"] = s.srgb == 1;
  return out;
}

}  // namespace shadelab::scene_file
