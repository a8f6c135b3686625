// Polling file watcher: which of a set of files changed (time, size, or existence) since last
// asked.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shadelab {

class FileWatch {
 public:
  // Starts watching `files` as they are now.
  void watch(const std::vector<std::string>& files);
  // True when any watched file's modification time, size or existence changed since watch()
  // or the previous call that returned true.
  bool changed();
  const std::vector<std::string>& files() const { return files_; }

 private:
  struct Stamp {
    int64_t time = -1;  // -1: missing
    int64_t size = -1;
    bool operator==(const Stamp&) const = default;
  };
  static Stamp stampOf(const std::string& file);
  std::vector<std::string> files_;
  std::vector<Stamp> stamps_;
};

}  // namespace shadelab
