// Whole-file reads and atomic writes (temp file + rename).
#include "base/file.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

std::vector<std::string>& readableRoots() {
  static std::vector<std::string> roots;  // set once, before any thread reads
  return roots;
}

std::string& refusedRead() {  // a grading worker's, which reads on one thread
  static std::string path;
  return path;
}

}  // namespace

void confineReads(std::vector<std::string> roots) {
  readableRoots() = std::move(roots);
}

std::string firstRefusedRead() {
  return refusedRead();
}

Result<std::vector<uint8_t>> readFile(const std::string& path, uint64_t maxBytes) {
  const std::vector<std::string>& roots = readableRoots();
  if (!roots.empty() && std::none_of(roots.begin(), roots.end(),
                                     [&](const std::string& r) { return within(r, path); })) {
    if (refusedRead().empty()) refusedRead() = path;
    return makeError("{}: outside the submission's folder {}", path, roots.front());
  }
  std::error_code ec;
  if (fs::is_directory(path, ec)) return makeError("{}: is a directory, expected a file", path);
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    return makeError("{}: not a regular file (a device or pipe?), expected a file", path);
  uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > maxBytes)
    return makeError("{}: {} bytes, more than the {} MiB a file may have", path, size,
                     maxBytes >> 20);
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError("{}: cannot open for reading: {}", path, std::strerror(errno));
  std::vector<uint8_t> bytes(ec ? 0 : size_t(size));
  in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
  if (in.bad() || size_t(in.gcount()) != bytes.size()) return makeError("{}: read error", path);
  // The file may have grown since: whatever is left, within the limit.
  for (char c; bytes.size() <= maxBytes && in.get(c);) bytes.push_back(uint8_t(c));
  if (bytes.size() > maxBytes)
    return makeError("{}: more than the {} MiB a file may have", path, maxBytes >> 20);
  return bytes;
}

Result<std::string> readTextFile(const std::string& path, uint64_t maxBytes) {
  auto bytes = readFile(path, maxBytes);
  if (!bytes) return bytes.error();
  return std::string(bytes->begin(), bytes->end());
}

Result<void> writeFileAtomic(const std::string& path, std::span<const uint8_t> bytes) {
  std::string tmp = fmt::format("{}.tmp.{}", path, ::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return makeError("{}: cannot write: {}", path, std::strerror(errno));
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  ok = (std::fflush(f) == 0) && ok;
  int savedErrno = errno;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    std::remove(tmp.c_str());
    return makeError("{}: write failed: {}", path, std::strerror(savedErrno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    savedErrno = errno;
    std::remove(tmp.c_str());
    return makeError("{}: cannot rename into place: {}", path, std::strerror(savedErrno));
  }
  return {};
}

Result<void> writeFileAtomic(const std::string& path, const std::string& text) {
  return writeFileAtomic(path,
                         std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

std::optional<std::string> findReferencedFile(const std::string& dir, const std::string& written) {
  namespace fs = std::filesystem;
  if (written.empty()) return std::nullopt;
  std::string forward = written;
  std::replace(forward.begin(), forward.end(), '\\', '/');
  std::vector<fs::path> tries;
  for (const std::string& w : {written, forward})
    tries.push_back(fs::path(w).is_absolute() || dir.empty() ? fs::path(w) : fs::path(dir) / w);
  tries.push_back(fs::path(dir.empty() ? "." : dir) / fs::path(forward).filename());
  for (const fs::path& p : tries) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.lexically_normal().string();
  }
  return std::nullopt;
}

std::string fileExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool within(const std::string& root, const std::string& path) {
  std::error_code ec;
  std::filesystem::path r = std::filesystem::weakly_canonical(root, ec);
  if (ec) return false;
  std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  if (ec) return false;
  auto [end, at] = std::mismatch(r.begin(), r.end(), p.begin(), p.end());
  return end == r.end();
}

}  // namespace shadelab
