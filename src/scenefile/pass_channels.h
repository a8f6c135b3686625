// A screen pass's channels in a scene file (docs/foreign-shaders.md, "Channels"): a name — a
// pass, a texture or volume key, "scene", "scene.depth", "environment", "keyboard" — or an object
// with the name as its "source" and Shadertoy's sampler settings: {"source", "filter", "wrap",
// "vflip", "srgb"}.
#pragma once

#include <map>
#include <string>

#include "scene/scene.h"
#include "scenefile/values.h"

namespace shadelab::scene_file {

// One channel of a pass; `passes`, `textures` and `volumes` are the names the file gives them.
struct ChannelNames {
  const std::map<std::string, int>& passes;
  const std::map<std::string, int>& textures;
  const std::map<std::string, int>& volumes;
};
Result<PassChannel> passChannel(const JsonValue& v, const ChannelNames& names);
// The channel as a scene file writes it: `source` alone where it has no sampler settings, else
// the object with the settings that differ from its kind's defaults.
OrderedJson passChannelJson(const PassChannel& c, const std::string& source);

}  // namespace shadelab::scene_file
