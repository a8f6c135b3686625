// File watching by polling: portable, and cheap for the dozen files of a shader tree.
#include "base/file_watch.h"

#include <filesystem>

namespace shadelab {

FileWatch::Stamp FileWatch::stampOf(const std::string& file) {
  std::error_code ec;
  auto time = std::filesystem::last_write_time(file, ec);
  if (ec) return {};
  auto size = std::filesystem::file_size(file, ec);
  if (ec) return {};
  return {int64_t(time.time_since_epoch().count()), int64_t(size)};
}

void FileWatch::watch(const std::vector<std::string>& files) {
  files_ = files;
  stamps_.clear();
  for (const std::string& f : files_) stamps_.push_back(stampOf(f));
}

bool FileWatch::changed() {
  bool any = false;
  for (size_t i = 0; i < files_.size(); ++i) {
    Stamp now = stampOf(files_[i]);
    if (!(now == stamps_[i])) {
      stamps_[i] = now;
      any = true;
    }
  }
  return any;
}

}  // namespace shadelab
