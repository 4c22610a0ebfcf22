#include "can/asc_log.h"

#include <cstdio>

namespace awdsim {

std::string AscLog(const std::vector<CanFrame>& frames) {
  constexpr const char* kDate = "Thu Jan 1 12:00:00.000 am 1970";
  std::string out;
  // a frame line is at most ~70 characters
  constexpr std::size_t kLineChars = 72;
  out.reserve(256 + frames.size() * kLineChars);
  out += std::string("date ") + kDate + "\n";
  out += "base hex  timestamps absolute\n";
  out += "internal events logged\n";
  out += "// version 7.0.0\n";
  out += std::string("Begin Triggerblock ") + kDate + "\n";
  out += "   0.000000 Start of measurement\n";
  char line[128];
  for (const CanFrame& f : frames) {
    char id[16];
    std::snprintf(id, sizeof id, f.extended ? "%Xx" : "%X", static_cast<unsigned>(f.id));
    int n = std::snprintf(line, sizeof line, "%11.6f 1  %-15s Rx   d %d", f.time_s, id, f.dlc);
    for (int b = 0; b < f.dlc; ++b) {
      n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), " %02X",
                         static_cast<unsigned>(f.data[static_cast<std::size_t>(b)]));
    }
    out.append(line, static_cast<std::size_t>(n));
    out += '\n';
  }
  out += "End TriggerBlock\n";
  return out;
}

}  // namespace awdsim
