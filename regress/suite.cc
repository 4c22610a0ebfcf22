#include "regress/suite.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

#include "common/input_error.h"
#include "metrics/metric_catalog.h"
#include "regress/yaml_fail.h"

namespace awdsim {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kNameCharset = "A-Za-z0-9_.-";

using regress_detail::Fail;

bool IsNameChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-';
}

bool IsName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), IsNameChar);
}

class SuiteReader {
 public:
  explicit SuiteReader(std::string file) : file_(std::move(file)) {}

  // a plain (unquoted) or quoted scalar as text
  std::string String(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) Fail(file_, node.Mark(), key, "expected a string");
    return node.Scalar();
  }

  // a plain scalar that is a finite number >= 0 (quoted "1e-6" is a string, not a number)
  double NonNegative(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Tag() != "?")
      Fail(file_, node.Mark(), key, "expected a number >= 0");
    const std::string& text = node.Scalar();
    double value = 0.0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (!text.empty() && *begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value) || value < 0.0)
      Fail(file_, node.Mark(), key, "expected a number >= 0, got '" + text + "'");
    return value;
  }

  // the members of a map, refusing duplicates and keys outside `allowed`
  template <typename Fn>
  void Members(const YAML::Node& map, const std::string& prefix,
               const std::vector<std::string_view>& allowed, Fn&& fn) const {
    if (!map.IsMap()) Fail(file_, map.Mark(), prefix, "expected a map");
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      const std::string full = prefix.empty() ? key : prefix + "." + key;
      if (!seen.insert(key).second) Fail(file_, kv.first.Mark(), full, "duplicate key");
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(file_, kv.first.Mark(), full, "unknown key (expected one of: " + list + ")");
      }
      fn(key, full, kv.first.Mark(), kv.second);
    }
  }

  Tolerance ReadTolerance(const YAML::Node& node, const std::string& key, Tolerance base) const {
    Members(
        node, key, {"absolute", "relative"},
        [&](const std::string& k, const std::string& full, const YAML::Mark&, const YAML::Node& v) {
          (k == "absolute" ? base.absolute : base.relative) = NonNegative(v, full);
        });
    return base;
  }

  std::vector<std::string> StringList(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) Fail(file_, node.Mark(), key, "expected a list of strings");
    std::vector<std::string> out;
    for (const YAML::Node& item : node) out.push_back(String(item, key));
    return out;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace

bool WithinTolerance(double base, double now, const Tolerance& tol) {
  if (std::isnan(base) || std::isnan(now)) return std::isnan(base) && std::isnan(now);
  if (base == now) return true;  // also equal infinities
  return std::abs(now - base) <= std::max(tol.absolute, tol.relative * std::abs(base));
}

Tolerance Suite::ToleranceFor(const std::string& metric_name) const {
  if (auto it = tolerances.find(metric_name); it != tolerances.end()) return it->second;
  if (auto it = tolerances.find(std::string(CatalogName(metric_name))); it != tolerances.end())
    return it->second;
  return default_tolerance;
}

Suite LoadSuiteString(const std::string& yaml, const std::string& file_label) {
  const SuiteReader r(file_label);
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    Fail(file_label, e.mark, "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap())
    Fail(file_label, root.Mark(), "", "expected a suite: a map with name and cases");

  Suite suite;
  suite.file = file_label;
  const fs::path folder = fs::path(file_label).parent_path();
  bool have_cases = false;
  YAML::Node tolerances_node;
  bool have_tolerances = false;
  r.Members(
      root, "", {"name", "tolerance", "tolerances", "cases"},
      [&](const std::string& key, const std::string&, const YAML::Mark&, const YAML::Node& value) {
        if (key == "name") {
          suite.name = r.String(value, key);
          if (!IsName(suite.name))
            Fail(file_label, value.Mark(), key,
                 "expected a name of characters " + std::string(kNameCharset));
        } else if (key == "tolerance") {
          suite.default_tolerance = r.ReadTolerance(value, key, {});
        } else if (key == "tolerances") {
          have_tolerances = true;
          tolerances_node = value;  // read after the default, whatever the key order
        } else {
          have_cases = true;
          if (!value.IsSequence() || value.size() == 0)
            Fail(file_label, value.Mark(), key, "expected a non-empty list of cases");
          for (const YAML::Node& item : value) {
            SuiteCase c;
            c.line = item.Mark().line + 1;
            YAML::Mark scenario_mark = item.Mark();
            r.Members(item, "cases", {"name", "scenario", "set", "metrics"},
                      [&](const std::string& k, const std::string& full, const YAML::Mark&,
                          const YAML::Node& v) {
                        if (k == "name") {
                          c.name = r.String(v, full);
                          if (!IsName(c.name))
                            Fail(file_label, v.Mark(), full,
                                 "expected a name of characters " + std::string(kNameCharset));
                        } else if (k == "scenario") {
                          const fs::path p = r.String(v, full);
                          c.scenario_file = (p.is_absolute() ? p : folder / p).string();
                          scenario_mark = v.Mark();
                        } else if (k == "set") {
                          c.overrides = r.StringList(v, full);
                        } else {
                          c.metrics = r.StringList(v, full);
                          for (std::size_t i = 0; i < c.metrics.size(); ++i) {
                            if (!IsMetricName(c.metrics[i]))
                              Fail(file_label, v[i].Mark(), full,
                                   "unknown metric '" + c.metrics[i] + "'" +
                                       MetricSuggestion(c.metrics[i]));
                          }
                        }
                      });
            if (c.scenario_file.empty())
              Fail(file_label, item.Mark(), "cases.scenario", "every case needs a scenario");
            if (c.name.empty()) c.name = fs::path(c.scenario_file).stem().string();
            for (const SuiteCase& other : suite.cases)
              if (other.name == c.name)
                Fail(file_label, item.Mark(), "cases.name",
                     "duplicate case name '" + c.name + "' (first at line " +
                         std::to_string(other.line) + "); give each case a name");
            suite.cases.push_back(std::move(c));
          }
        }
      });
  if (suite.name.empty()) Fail(file_label, root.Mark(), "name", "missing: the suite's name");
  if (!have_cases) Fail(file_label, root.Mark(), "cases", "missing: the list of cases");
  if (have_tolerances) {
    r.Members(tolerances_node, "tolerances", {},
              [&](const std::string& key, const std::string& full, const YAML::Mark& mark,
                  const YAML::Node& value) {
                if (!IsMetricName(CatalogName(key)))
                  Fail(file_label, mark, full, "unknown metric" + MetricSuggestion(key));
                suite.tolerances[key] = r.ReadTolerance(value, full, suite.default_tolerance);
              });
  }
  return suite;
}

Suite LoadSuiteFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    InputLocation where;
    where.file = path;
    throw InputError(where, "cannot open the suite file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return LoadSuiteString(text.str(), path);
}

}  // namespace awdsim
