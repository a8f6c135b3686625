// GL debug output (KHR_debug): messages collected per context; errors fail tests.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

struct DebugMessage {
  bool error = false;  // type ERROR or UNDEFINED_BEHAVIOR, or severity HIGH
  std::string text;    // "source/type/severity: message"
};

// Receives the context's debug messages. Its address is handed to GL: keep it where it is.
class DebugLog {
 public:
  // Installs the callback on the current context (synchronous, all messages) when KHR_debug is
  // there; returns false when it is not.
  bool install();
  // Errors are also printed to stderr as they arrive, unless quiet.
  void setQuiet(bool quiet) { quiet_ = quiet; }

  int errorCount() const { return errors_; }
  const std::vector<DebugMessage>& messages() const { return messages_; }
  void clear() {
    messages_.clear();
    errors_ = 0;
  }

  void receive(unsigned source, unsigned type, unsigned severity, const char* message);

 private:
  std::vector<DebugMessage> messages_;
  int errors_ = 0;
  bool quiet_ = false;
};

}  // namespace shadelab
