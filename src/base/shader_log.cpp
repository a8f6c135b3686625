// The driver-log translation (base/shader_log.h): Mesa's, NVIDIA's and AMD's/Intel's forms.
#include "base/shader_log.h"

#include <cctype>
#include <charconv>
#include <cstring>
#include <string_view>

#include "base/glsl_text.h"

namespace shadelab {

namespace {

// Reads digits at `pos`; false when there are none.
bool readNumber(const std::string& s, size_t& pos, std::string& out) {
  size_t start = pos;
  while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) ++pos;
  out = s.substr(start, pos - start);
  return pos > start;
}

bool consume(const std::string& s, size_t& pos, std::string_view text) {
  if (s.compare(pos, text.size(), text) != 0) return false;
  pos += text.size();
  return true;
}

// "0:12(5): msg" (Mesa), "0(12) : msg" (NVIDIA), "ERROR: 0:12: msg" (AMD, Intel).
bool parseLogLine(const std::string& line, std::string& source, std::string& number,
                  std::string& message) {
  size_t pos = 0;
  std::string severity;
  for (const char* s : {"ERROR: ", "WARNING: "})
    if (consume(line, pos, s)) severity = std::string(s, std::strlen(s) - 2);
  std::string column;
  if (!readNumber(line, pos, source)) return false;
  if (severity.empty() && consume(line, pos, "(")) {  // NVIDIA
    if (!readNumber(line, pos, number) || !consume(line, pos, ") : ")) return false;
  } else {
    if (!consume(line, pos, ":") || !readNumber(line, pos, number)) return false;
    if (consume(line, pos, "(") && !(readNumber(line, pos, column) && consume(line, pos, ")")))
      return false;
    if (!consume(line, pos, ": ")) return false;
  }
  message = (severity.empty() ? "" : severity + ": ") + line.substr(pos);
  return true;
}

// GLSL ES 3.00 (WebGL2, ANGLE's words) refusing an int where a float is wanted, which desktop
// GLSL 1.20 and later convert: BRDF Explorer's files lean on it (1 - f0).
bool implicitIntToFloat(const std::string& message) {
  bool refused = message.find("wrong operand types") != std::string::npos ||
                 message.find("cannot convert from") != std::string::npos;
  return refused && message.find("int'") != std::string::npos &&
         message.find("float'") != std::string::npos;
}

}  // namespace

std::string translateShaderLog(const std::string& log, const std::vector<std::string>& files) {
  std::string out, hinted;  // hinted: where the int -> float hint was given ("file:line")
  for (const std::string& line : splitLines(log)) {
    std::string source, number, message, text = line;
    if (parseLogLine(line, source, number, message)) {
      size_t i = 0;
      auto [end, ec] = std::from_chars(source.data(), source.data() + source.size(), i);
      std::string file =
          ec == std::errc() && i < files.size() ? files[i] : "<source " + source + ">";
      text = file + ":" + number + ": " + message;
      if (implicitIntToFloat(message)) {  // its cascade at the same line (an int '=' ...) is one
        if (hinted == file + ":" + number) continue;
        hinted = file + ":" + number;
        text += " (GLSL ES converts no int to float, as desktop GLSL does: write 1.0, not 1)";
      }
    }
    if (trimmed(text).empty()) continue;
    if (!out.empty()) out += "\n";
    out += text;
  }
  return out;
}

}  // namespace shadelab
