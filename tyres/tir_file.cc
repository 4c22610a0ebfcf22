#include "tyres/tir_file.h"

#include <cctype>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include "common/input_error.h"

namespace awdsim {
namespace {

// how a field is treated when the file lacks it
enum class Need { kRequired, kDefault, kOptional };

struct Field {
  const char* section;  // where MF-Tyre 6.2 puts the key (named in errors)
  const char* key;
  double TyreProperties::*member;
  Need need;
};

// the one field list: loading, and the names in every message
constexpr Field kFields[] = {
    {"MODEL", "LONGVL", &TyreProperties::longvl_m_s, Need::kRequired},
    {"MODEL", "VXLOW", &TyreProperties::vxlow_m_s, Need::kDefault},
    {"DIMENSION", "UNLOADED_RADIUS", &TyreProperties::unloaded_radius_m, Need::kRequired},
    {"DIMENSION", "WIDTH", &TyreProperties::width_m, Need::kOptional},
    {"DIMENSION", "RIM_RADIUS", &TyreProperties::rim_radius_m, Need::kOptional},
    {"OPERATING_CONDITIONS", "INFLPRES", &TyreProperties::inflpres_Pa, Need::kOptional},
    {"OPERATING_CONDITIONS", "NOMPRES", &TyreProperties::nompres_Pa, Need::kOptional},
    {"VERTICAL", "FNOMIN", &TyreProperties::fnomin_N, Need::kRequired},
    {"VERTICAL", "VERTICAL_STIFFNESS", &TyreProperties::vertical_stiffness_N_m, Need::kRequired},
    {"VERTICAL", "VERTICAL_DAMPING", &TyreProperties::vertical_damping_N_s_m, Need::kOptional},
    {"VERTICAL", "BREFF", &TyreProperties::breff, Need::kRequired},
    {"VERTICAL", "DREFF", &TyreProperties::dreff, Need::kRequired},
    {"VERTICAL", "FREFF", &TyreProperties::freff, Need::kRequired},
    {"VERTICAL", "Q_RE0", &TyreProperties::q_re0, Need::kDefault},
    {"VERTICAL", "Q_V1", &TyreProperties::q_v1, Need::kDefault},
    {"VERTICAL", "Q_FZ1", &TyreProperties::q_fz1, Need::kOptional},
    {"VERTICAL", "Q_FZ2", &TyreProperties::q_fz2, Need::kDefault},
    {"VERTICAL", "PFZ1", &TyreProperties::pfz1, Need::kDefault},
    {"STRUCTURAL", "LONGITUDINAL_STIFFNESS", &TyreProperties::longitudinal_stiffness_N_m,
     Need::kOptional},
    {"STRUCTURAL", "LATERAL_STIFFNESS", &TyreProperties::lateral_stiffness_N_m, Need::kOptional},
    {"STRUCTURAL", "PCFX1", &TyreProperties::pcfx1, Need::kDefault},
    {"STRUCTURAL", "PCFX2", &TyreProperties::pcfx2, Need::kDefault},
    {"STRUCTURAL", "PCFX3", &TyreProperties::pcfx3, Need::kDefault},
    {"STRUCTURAL", "PCFY1", &TyreProperties::pcfy1, Need::kDefault},
    {"STRUCTURAL", "PCFY2", &TyreProperties::pcfy2, Need::kDefault},
    {"STRUCTURAL", "PCFY3", &TyreProperties::pcfy3, Need::kDefault},
    {"VERTICAL_FORCE_RANGE", "FZMIN", &TyreProperties::fzmin_N, Need::kOptional},
    {"VERTICAL_FORCE_RANGE", "FZMAX", &TyreProperties::fzmax_N, Need::kOptional},
    {"LONG_SLIP_RANGE", "KPUMIN", &TyreProperties::kpumin, Need::kOptional},
    {"LONG_SLIP_RANGE", "KPUMAX", &TyreProperties::kpumax, Need::kOptional},
    {"SLIP_ANGLE_RANGE", "ALPMIN", &TyreProperties::alpmin_rad, Need::kOptional},
    {"SLIP_ANGLE_RANGE", "ALPMAX", &TyreProperties::alpmax_rad, Need::kOptional},
    {"INCLINATION_ANGLE_RANGE", "CAMMIN", &TyreProperties::cammin_rad, Need::kOptional},
    {"INCLINATION_ANGLE_RANGE", "CAMMAX", &TyreProperties::cammax_rad, Need::kOptional},
    {"SCALING_COEFFICIENTS", "LFZO", &TyreProperties::lfzo, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LCX", &TyreProperties::lcx, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LMUX", &TyreProperties::lmux, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LEX", &TyreProperties::lex, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LKX", &TyreProperties::lkx, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LHX", &TyreProperties::lhx, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LVX", &TyreProperties::lvx, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LCY", &TyreProperties::lcy, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LMUY", &TyreProperties::lmuy, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LEY", &TyreProperties::ley, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LKY", &TyreProperties::lky, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LKYC", &TyreProperties::lkyc, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LKZC", &TyreProperties::lkzc, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LHY", &TyreProperties::lhy, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LVY", &TyreProperties::lvy, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LTR", &TyreProperties::ltr, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LRES", &TyreProperties::lres, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LXAL", &TyreProperties::lxal, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LYKA", &TyreProperties::lyka, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LVYKA", &TyreProperties::lvyka, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LS", &TyreProperties::ls, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LMY", &TyreProperties::lmy, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LSGKP", &TyreProperties::lsgkp, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LSGAL", &TyreProperties::lsgal, Need::kDefault},
    {"SCALING_COEFFICIENTS", "LMUV", &TyreProperties::lmuv, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PCX1", &TyreProperties::pcx1, Need::kRequired},
    {"LONGITUDINAL_COEFFICIENTS", "PDX1", &TyreProperties::pdx1, Need::kRequired},
    {"LONGITUDINAL_COEFFICIENTS", "PDX2", &TyreProperties::pdx2, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PDX3", &TyreProperties::pdx3, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PEX1", &TyreProperties::pex1, Need::kRequired},
    {"LONGITUDINAL_COEFFICIENTS", "PEX2", &TyreProperties::pex2, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PEX3", &TyreProperties::pex3, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PEX4", &TyreProperties::pex4, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PKX1", &TyreProperties::pkx1, Need::kRequired},
    {"LONGITUDINAL_COEFFICIENTS", "PKX2", &TyreProperties::pkx2, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PKX3", &TyreProperties::pkx3, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PHX1", &TyreProperties::phx1, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PHX2", &TyreProperties::phx2, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PVX1", &TyreProperties::pvx1, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PVX2", &TyreProperties::pvx2, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PPX1", &TyreProperties::ppx1, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PPX2", &TyreProperties::ppx2, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PPX3", &TyreProperties::ppx3, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PPX4", &TyreProperties::ppx4, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "RBX1", &TyreProperties::rbx1, Need::kRequired},
    {"LONGITUDINAL_COEFFICIENTS", "RBX2", &TyreProperties::rbx2, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "RBX3", &TyreProperties::rbx3, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "RCX1", &TyreProperties::rcx1, Need::kRequired},
    {"LONGITUDINAL_COEFFICIENTS", "REX1", &TyreProperties::rex1, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "REX2", &TyreProperties::rex2, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "RHX1", &TyreProperties::rhx1, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PTX1", &TyreProperties::ptx1, Need::kOptional},
    {"LONGITUDINAL_COEFFICIENTS", "PTX2", &TyreProperties::ptx2, Need::kDefault},
    {"LONGITUDINAL_COEFFICIENTS", "PTX3", &TyreProperties::ptx3, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PCY1", &TyreProperties::pcy1, Need::kRequired},
    {"LATERAL_COEFFICIENTS", "PDY1", &TyreProperties::pdy1, Need::kRequired},
    {"LATERAL_COEFFICIENTS", "PDY2", &TyreProperties::pdy2, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PDY3", &TyreProperties::pdy3, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PEY1", &TyreProperties::pey1, Need::kRequired},
    {"LATERAL_COEFFICIENTS", "PEY2", &TyreProperties::pey2, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PEY3", &TyreProperties::pey3, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PEY4", &TyreProperties::pey4, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PEY5", &TyreProperties::pey5, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PKY1", &TyreProperties::pky1, Need::kRequired},
    {"LATERAL_COEFFICIENTS", "PKY2", &TyreProperties::pky2, Need::kRequired},
    {"LATERAL_COEFFICIENTS", "PKY3", &TyreProperties::pky3, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PKY4", &TyreProperties::pky4, Need::kRequired},
    {"LATERAL_COEFFICIENTS", "PKY5", &TyreProperties::pky5, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PKY6", &TyreProperties::pky6, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PKY7", &TyreProperties::pky7, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PHY1", &TyreProperties::phy1, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PHY2", &TyreProperties::phy2, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PHY3", &TyreProperties::phy3, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PVY1", &TyreProperties::pvy1, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PVY2", &TyreProperties::pvy2, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PVY3", &TyreProperties::pvy3, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PVY4", &TyreProperties::pvy4, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PPY1", &TyreProperties::ppy1, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PPY2", &TyreProperties::ppy2, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PPY3", &TyreProperties::ppy3, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PPY4", &TyreProperties::ppy4, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PPY5", &TyreProperties::ppy5, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RBY1", &TyreProperties::rby1, Need::kRequired},
    {"LATERAL_COEFFICIENTS", "RBY2", &TyreProperties::rby2, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RBY3", &TyreProperties::rby3, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RBY4", &TyreProperties::rby4, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RCY1", &TyreProperties::rcy1, Need::kRequired},
    {"LATERAL_COEFFICIENTS", "REY1", &TyreProperties::rey1, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "REY2", &TyreProperties::rey2, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RHY1", &TyreProperties::rhy1, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RHY2", &TyreProperties::rhy2, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RVY1", &TyreProperties::rvy1, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RVY2", &TyreProperties::rvy2, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RVY3", &TyreProperties::rvy3, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RVY4", &TyreProperties::rvy4, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RVY5", &TyreProperties::rvy5, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "RVY6", &TyreProperties::rvy6, Need::kDefault},
    {"LATERAL_COEFFICIENTS", "PTY1", &TyreProperties::pty1, Need::kOptional},
    {"LATERAL_COEFFICIENTS", "PTY2", &TyreProperties::pty2, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QBZ1", &TyreProperties::qbz1, Need::kRequired},
    {"ALIGNING_COEFFICIENTS", "QBZ2", &TyreProperties::qbz2, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QBZ3", &TyreProperties::qbz3, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QBZ4", &TyreProperties::qbz4, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QBZ5", &TyreProperties::qbz5, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QBZ9", &TyreProperties::qbz9, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QBZ10", &TyreProperties::qbz10, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QCZ1", &TyreProperties::qcz1, Need::kRequired},
    {"ALIGNING_COEFFICIENTS", "QDZ1", &TyreProperties::qdz1, Need::kRequired},
    {"ALIGNING_COEFFICIENTS", "QDZ2", &TyreProperties::qdz2, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QDZ3", &TyreProperties::qdz3, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QDZ4", &TyreProperties::qdz4, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QDZ6", &TyreProperties::qdz6, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QDZ7", &TyreProperties::qdz7, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QDZ8", &TyreProperties::qdz8, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QDZ9", &TyreProperties::qdz9, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QDZ10", &TyreProperties::qdz10, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QDZ11", &TyreProperties::qdz11, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QEZ1", &TyreProperties::qez1, Need::kRequired},
    {"ALIGNING_COEFFICIENTS", "QEZ2", &TyreProperties::qez2, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QEZ3", &TyreProperties::qez3, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QEZ4", &TyreProperties::qez4, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QEZ5", &TyreProperties::qez5, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QHZ1", &TyreProperties::qhz1, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QHZ2", &TyreProperties::qhz2, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QHZ3", &TyreProperties::qhz3, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "QHZ4", &TyreProperties::qhz4, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "PPZ1", &TyreProperties::ppz1, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "PPZ2", &TyreProperties::ppz2, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "SSZ1", &TyreProperties::ssz1, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "SSZ2", &TyreProperties::ssz2, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "SSZ3", &TyreProperties::ssz3, Need::kDefault},
    {"ALIGNING_COEFFICIENTS", "SSZ4", &TyreProperties::ssz4, Need::kDefault},
    {"ROLLING_COEFFICIENTS", "QSY1", &TyreProperties::qsy1, Need::kDefault},
    {"ROLLING_COEFFICIENTS", "QSY2", &TyreProperties::qsy2, Need::kDefault},
    {"ROLLING_COEFFICIENTS", "QSY3", &TyreProperties::qsy3, Need::kDefault},
    {"ROLLING_COEFFICIENTS", "QSY4", &TyreProperties::qsy4, Need::kDefault},
    {"ROLLING_COEFFICIENTS", "QSY5", &TyreProperties::qsy5, Need::kDefault},
    {"ROLLING_COEFFICIENTS", "QSY6", &TyreProperties::qsy6, Need::kDefault},
    {"ROLLING_COEFFICIENTS", "QSY7", &TyreProperties::qsy7, Need::kDefault},
    {"ROLLING_COEFFICIENTS", "QSY8", &TyreProperties::qsy8, Need::kDefault},
};

// one "KEY = value" line as found in the file
struct Entry {
  std::string section;
  std::string value;
  int line{0};
  int column{0};  // 1-based column of the value
  bool quoted{false};
  bool used{false};
};

struct ParsedFile {
  std::map<std::string, Entry> entries;      // by upper-case key, first occurrence
  std::map<std::string, int> section_lines;  // section name -> line of its header
  int ignored_lines{0};                      // non-key lines of sections we do not read
};

[[noreturn]] void Fail(const std::string& file, int line, int column, const std::string& key,
                       const std::string& problem) {
  throw InputError(InputLocation{file, line, column, key}, problem);
}

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string_view Trim(std::string_view s) {
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool IsKey(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_')) return false;
  }
  return true;
}

// a key we read (so a second occurrence is an error rather than noise)
bool IsUsedKey(const std::string& key) {
  if (key == "FITTYP") return true;
  for (const Field& f : kFields) {
    if (key == f.key) return true;
  }
  return false;
}

// sections whose lines must all be "KEY = value"
bool IsReadSection(const std::string& section) {
  if (section == "MODEL" || section == "UNITS") return true;
  for (const Field& f : kFields) {
    if (section == f.section) return true;
  }
  return false;
}

// C-locale decimal number with optional sign and exponent, all of the text, finite
bool ParseNumber(std::string_view text, double* out) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') {
    text.remove_prefix(1);
  }
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *out, std::chars_format::general);
  return ec == std::errc() && ptr == end && std::isfinite(*out);
}

ParsedFile Scan(const std::string& text, const std::string& file) {
  ParsedFile parsed;
  std::string section;  // current section, upper case; empty before the first header
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string_view line = Trim(raw);
    if (line.empty() || line.front() == '$' || line.front() == '!') continue;
    const int indent = static_cast<int>(line.data() - raw.data());
    // section header
    if (line.front() == '[') {
      const std::size_t close = line.find(']');
      const std::string name = Upper(Trim(
          line.substr(1, close == std::string_view::npos ? std::string_view::npos : close - 1)));
      if (close == std::string_view::npos || !IsKey(name)) {
        Fail(file, line_no, indent + 1, "", "malformed section header, expected [NAME]");
      }
      section = name;
      parsed.section_lines.emplace(section, line_no);
      continue;
    }
    const bool strict = IsReadSection(section);
    const std::size_t eq = line.find('=');
    const std::string key = Upper(Trim(line.substr(0, eq)));
    if (eq == std::string_view::npos || !IsKey(key)) {
      if (strict) {
        Fail(file, line_no, indent + 1, section, "expected KEY = value");
      }
      ++parsed.ignored_lines;  // e.g. the tables of [SHAPE]
      continue;
    }
    // value: a quoted string, or the text up to a '$' comment
    std::string_view rest = line.substr(eq + 1);
    const std::size_t lead = rest.find_first_not_of(" \t");
    rest = lead == std::string_view::npos ? std::string_view() : rest.substr(lead);
    const int column = indent + static_cast<int>(line.size() - rest.size()) + 1;
    Entry entry;
    entry.section = section;
    entry.line = line_no;
    entry.column = column;
    if (!rest.empty() && (rest.front() == '\'' || rest.front() == '"')) {
      const std::size_t close = rest.find(rest.front(), 1);
      if (close == std::string_view::npos) {
        Fail(file, line_no, column, section + "." + key, "unterminated quoted string");
      }
      const std::string_view after = Trim(rest.substr(close + 1));
      if (!after.empty() && after.front() != '$' && strict) {
        Fail(file, line_no, column, section + "." + key,
             "unexpected text after the quoted string: '" + std::string(after) + "'");
      }
      entry.value = std::string(rest.substr(1, close - 1));
      entry.quoted = true;
    } else {
      entry.value = std::string(Trim(rest.substr(0, rest.find('$'))));
      if (entry.value.empty() && strict) {
        Fail(file, line_no, column, section + "." + key, "missing value after '='");
      }
    }
    const auto [it, inserted] = parsed.entries.emplace(key, entry);
    if (!inserted) {
      if (IsUsedKey(key)) {
        Fail(file, line_no, column, section + "." + key,
             "given twice (first at line " + std::to_string(it->second.line) + ")");
      }
      ++parsed.ignored_lines;
    }
  }
  return parsed;
}

class Reader {
 public:
  Reader(ParsedFile parsed, std::string file)
      : parsed_(std::move(parsed)), file_(std::move(file)) {}

  Entry* Find(const std::string& key) {
    const auto it = parsed_.entries.find(key);
    return it == parsed_.entries.end() ? nullptr : &it->second;
  }

  [[noreturn]] void FailMissing(const std::string& section, const std::string& key,
                                const std::string& why) const {
    const auto it = parsed_.section_lines.find(section);
    const int line = it == parsed_.section_lines.end() ? 0 : it->second;
    Fail(file_, line, 0, section + "." + key,
         "missing from [" + section + "]" + (line == 0 ? " (section absent)" : "") + ": " + why);
  }

  [[noreturn]] void FailAt(const Entry& e, const std::string& key,
                           const std::string& problem) const {
    Fail(file_, e.line, e.column, e.section + "." + key, problem);
  }

  double Number(Entry& e, const std::string& key) const {
    double v = 0.0;
    if (e.quoted || !ParseNumber(e.value, &v)) {
      FailAt(e, key, "malformed number '" + e.value + "'");
    }
    e.used = true;
    return v;
  }

  int UnusedCount() const {
    int n = parsed_.ignored_lines;
    for (const auto& [key, e] : parsed_.entries) n += e.used ? 0 : 1;
    return n;
  }

  const std::string& file() const { return file_; }

 private:
  ParsedFile parsed_;
  std::string file_;
};

// [UNITS]: the model is SI; a file in other units is refused rather than converted
void CheckUnits(Reader& r) {
  struct Unit {
    const char* key;
    std::set<std::string> accepted;
  };
  const Unit units[] = {{"LENGTH", {"METER", "METRE", "M"}},
                        {"FORCE", {"NEWTON", "N"}},
                        {"ANGLE", {"RADIAN", "RADIANS", "RAD"}},
                        {"MASS", {"KG", "KILOGRAM"}},
                        {"TIME", {"SECOND", "SECONDS", "S", "SEC"}}};
  for (const Unit& u : units) {
    Entry* e = r.Find(u.key);
    if (e == nullptr || e->section != "UNITS") continue;  // absent: SI, the standard default
    e->used = true;
    if (u.accepted.count(Upper(Trim(e->value))) == 0) {
      r.FailAt(*e, u.key,
               "unit '" + e->value +
                   "' not supported: awdsim reads .tir files in SI units "
                   "(meter, newton, radians, kg, second)");
    }
  }
}

void CheckPositive(Reader& r, const TyreProperties& p, double TyreProperties::*member,
                   const char* key, bool optional) {
  const double v = p.*member;
  if (optional && std::isnan(v)) return;
  if (!(v > 0.0)) {
    Entry* e = r.Find(key);
    if (e == nullptr) return;  // a default: positive by construction
    r.FailAt(*e, key, "must be > 0, got " + e->value);
  }
}

}  // namespace

TyreProperties ParseTir(const std::string& text, const std::string& file_label) {
  Reader r(Scan(text, file_label), file_label);
  TyreProperties p;
  p.file_label = file_label;

  // version first: it decides which coefficients are required
  Entry* fittyp = r.Find("FITTYP");
  if (fittyp == nullptr) {
    r.FailMissing("MODEL", "FITTYP", "the Magic Formula version (61 or 62 for MF 6.1/6.2)");
  }
  const double fit = r.Number(*fittyp, "FITTYP");
  if (fit == 61.0) {
    p.version = MagicFormulaVersion::kMF61;
  } else if (fit == 62.0) {
    p.version = MagicFormulaVersion::kMF62;
  } else if (fit == 6.0) {
    p.version = MagicFormulaVersion::kMF52;
  } else {
    r.FailAt(*fittyp, "FITTYP",
             "unsupported Magic Formula version " + fittyp->value +
                 ": awdsim reads FITTYP 61 and 62 (MF 6.1/6.2) and 6 (MF 5.2)");
  }
  p.fittyp = static_cast<int>(fit);
  const bool mf52 = p.version == MagicFormulaVersion::kMF52;

  CheckUnits(r);

  for (const Field& f : kFields) {
    Entry* e = r.Find(f.key);
    if (e == nullptr) {
      const bool fixed_in_52 = mf52 && std::strcmp(f.key, "PKY4") == 0;
      if (f.need == Need::kRequired && !fixed_in_52) {
        r.FailMissing(f.section, f.key, "required coefficient (no standard default)");
      }
      continue;
    }
    p.*(f.member) = r.Number(*e, f.key);
  }
  // MF 5.2: Kya = PKY1·Fz0'·sin(2·atan(Fz/(PKY2·Fz0'))), i.e. PKY4 = 2 and no pressure terms
  if (mf52) {
    p.pky4 = 2.0;
    for (double TyreProperties::*m :
         {&TyreProperties::ppx1, &TyreProperties::ppx2, &TyreProperties::ppx3,
          &TyreProperties::ppx4, &TyreProperties::ppy1, &TyreProperties::ppy2,
          &TyreProperties::ppy3, &TyreProperties::ppy4, &TyreProperties::ppy5,
          &TyreProperties::ppz1, &TyreProperties::ppz2}) {
      p.*m = 0.0;
    }
  }

  // ranges that the formulas need
  CheckPositive(r, p, &TyreProperties::fnomin_N, "FNOMIN", false);
  CheckPositive(r, p, &TyreProperties::unloaded_radius_m, "UNLOADED_RADIUS", false);
  CheckPositive(r, p, &TyreProperties::vertical_stiffness_N_m, "VERTICAL_STIFFNESS", false);
  CheckPositive(r, p, &TyreProperties::longvl_m_s, "LONGVL", false);
  CheckPositive(r, p, &TyreProperties::vxlow_m_s, "VXLOW", false);
  CheckPositive(r, p, &TyreProperties::q_re0, "Q_RE0", false);
  CheckPositive(r, p, &TyreProperties::lfzo, "LFZO", false);
  CheckPositive(r, p, &TyreProperties::lmux, "LMUX", false);
  CheckPositive(r, p, &TyreProperties::lmuy, "LMUY", false);
  CheckPositive(r, p, &TyreProperties::pcx1, "PCX1", false);
  CheckPositive(r, p, &TyreProperties::pcy1, "PCY1", false);
  CheckPositive(r, p, &TyreProperties::qcz1, "QCZ1", false);
  CheckPositive(r, p, &TyreProperties::inflpres_Pa, "INFLPRES", true);
  CheckPositive(r, p, &TyreProperties::nompres_Pa, "NOMPRES", true);
  CheckPositive(r, p, &TyreProperties::longitudinal_stiffness_N_m, "LONGITUDINAL_STIFFNESS", true);
  CheckPositive(r, p, &TyreProperties::lateral_stiffness_N_m, "LATERAL_STIFFNESS", true);
  if (p.pky2 == 0.0) {
    r.FailAt(*r.Find("PKY2"), "PKY2", "must not be 0 (Kya divides by it)");
  }
  if (p.lmuv < 0.0) {
    r.FailAt(*r.Find("LMUV"), "LMUV", "must be >= 0, got " + r.Find("LMUV")->value);
  }
  if (!std::isnan(p.vertical_damping_N_s_m) && p.vertical_damping_N_s_m < 0.0) {
    Entry* e = r.Find("VERTICAL_DAMPING");
    r.FailAt(*e, "VERTICAL_DAMPING", "must be >= 0, got " + e->value);
  }

  // relaxation lengths: MF 6.x carcass stiffnesses, else the MF 5.2 PTX/PTY coefficients
  if (std::isnan(p.longitudinal_stiffness_N_m) && std::isnan(p.ptx1)) {
    r.FailMissing("STRUCTURAL", "LONGITUDINAL_STIFFNESS",
                  "needed for the relaxation length sigma_kappa = Kxk/Cx (or give the MF 5.2 "
                  "PTX1..PTX3)");
  }
  if (std::isnan(p.lateral_stiffness_N_m)) {
    if (std::isnan(p.pty1)) {
      r.FailMissing("STRUCTURAL", "LATERAL_STIFFNESS",
                    "needed for the relaxation length sigma_alpha = |Kya|/Cy (or give the MF "
                    "5.2 PTY1, PTY2)");
    }
    if (!(p.pty2 > 0.0)) {
      Entry* e = r.Find("PTY2");
      if (e == nullptr) {
        r.FailMissing("LATERAL_COEFFICIENTS", "PTY2", "MF 5.2 relaxation length needs PTY2 > 0");
      }
      r.FailAt(*e, "PTY2", "must be > 0, got " + e->value);
    }
  }

  p.ignored_key_count = r.UnusedCount();
  return p;
}

TyreProperties LoadTirFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    Fail(path, 0, 0, "", "cannot read tyre property file: is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    Fail(path, 0, 0, "", std::string("cannot open tyre property file: ") + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    Fail(path, 0, 0, "", "cannot read tyre property file");
  }
  return ParseTir(text.str(), path);
}

}  // namespace awdsim
