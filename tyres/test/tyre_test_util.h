#pragma once
// Shared helpers of the tyre tests: the shipped TNO file and text surgery on copies of it.

#include <fstream>
#include <sstream>
#include <string>

namespace awdsim::test {

inline std::string ShippedTirPath() {
  return std::string(AWDSIM_SOURCE_DIR) + "/tyres/data/TNO_car205_60R15.tir";
}

inline std::string ShippedTirText() {
  std::ifstream in(ShippedTirPath(), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// 1-based number of the first line that starts with `prefix` (0 if none)
inline int LineOf(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.rfind(prefix, 0) == 0) return n;
  }
  return 0;
}

// the text with the whole line starting with `prefix` replaced (no line end in `line`)
inline std::string ReplaceLine(const std::string& text, const std::string& prefix,
                               const std::string& line) {
  const std::size_t at = text.rfind("\n" + prefix) + 1;
  const std::size_t end = text.find('\n', at);
  return text.substr(0, at) + line + (line.empty() ? "" : "\r") + text.substr(end);
}

}  // namespace awdsim::test
