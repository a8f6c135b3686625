// Whole-file reads, and writes that never leave a half-written file behind.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "base/error.h"

namespace shadelab {

// Whole regular files (not devices or pipes, which might never end), at most maxBytes, checked
// before reading.
inline constexpr uint64_t kMaxFileBytes = uint64_t(1) << 30;
Result<std::vector<uint8_t>> readFile(const std::string& path, uint64_t maxBytes = kMaxFileBytes);
Result<std::string> readTextFile(const std::string& path, uint64_t maxBytes = kMaxFileBytes);

// Writes to a temporary file next to `path`, then renames it into place.
Result<void> writeFileAtomic(const std::string& path, std::span<const uint8_t> bytes);
Result<void> writeFileAtomic(const std::string& path, const std::string& text);

// A file that a model names (a texture, a material library): the path as written (relative to
// `dir` unless absolute), else with '\\' read as '/', else its file name alone in `dir` — as
// Blender and three.js look for a path written on another machine. nullopt when none is a
// regular file.
std::optional<std::string> findReferencedFile(const std::string& dir, const std::string& written);

// Lower-cased extension without the dot ("png"), or "" when there is none.
std::string fileExtension(const std::string& path);

// Whether `path` lies inside the folder `root` once both are made absolute and their symbolic
// links followed (a path that does not exist yet: as far as it does).
bool within(const std::string& root, const std::string& path);
// The folders this process may read files from (`grade`'s worker: the submission's folder, the
// lab's shaders, the reference's folder); empty, the default: anywhere. readFile (and every
// loader above it: images, models, shaders, scene files) then refuses any other path, naming it.
void confineReads(std::vector<std::string> roots);
// The first path readFile refused since, if any (a loader may carry on without the file).
std::string firstRefusedRead();

}  // namespace shadelab
