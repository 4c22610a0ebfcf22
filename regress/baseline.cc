#include "regress/baseline.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/input_error.h"
#include "output/json_writer.h"
#include "output/run_output.h"
#include "regress/yaml_fail.h"

namespace awdsim {
namespace {

constexpr const char* kFormat = "awdsim-regression-baseline-1";

using regress_detail::Fail;

std::string Text(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) Fail(file, node.Mark(), key, "expected a string");
  return node.Scalar();
}

// a JSON number (exact, std::from_chars on the text) or null (NaN)
double Number(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (node.IsNull()) return std::numeric_limits<double>::quiet_NaN();
  if (!node.IsScalar() || node.Tag() != "?")
    Fail(file, node.Mark(), key, "expected a number or null");
  const std::string& text = node.Scalar();
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value))
    Fail(file, node.Mark(), key, "expected a number or null, got '" + text + "'");
  return value;
}

}  // namespace

std::string BaselineJson(const Baseline& b) {
  JsonWriter w;
  w.BeginObject();
  w.KeyString("format", kFormat);
  w.KeyString("suite", b.suite);
  w.KeyString("awdsim_version", b.awdsim_version);
  w.Key("cases");
  w.BeginObject();
  for (const auto& [name, metrics] : b.cases) {  // std::map: sorted by name
    w.Key(name);
    w.BeginObject();
    for (const auto& [metric, value] : metrics) w.KeyNumber(metric, value);
    w.EndObject();
  }
  w.EndObject();
  w.EndObject();
  return w.str();
}

Baseline LoadBaselineString(const std::string& json, const std::string& file_label) {
  YAML::Node root;
  try {
    root = YAML::Load(json);
  } catch (const YAML::Exception& e) {
    Fail(file_label, e.mark, "", "not a readable baseline (JSON syntax error: " + e.msg + ")");
  }
  if (!root.IsMap() || !root["format"] || !root["format"].IsScalar() ||
      root["format"].Scalar() != kFormat)
    Fail(file_label, root.Mark(), "format",
         std::string("not a regression baseline (expected \"format\": \"") + kFormat + "\")");
  Baseline b;
  if (!root["suite"]) Fail(file_label, root.Mark(), "suite", "missing");
  b.suite = Text(root["suite"], file_label, "suite");
  if (root["awdsim_version"])
    b.awdsim_version = Text(root["awdsim_version"], file_label, "awdsim_version");
  const YAML::Node cases = root["cases"];
  if (!cases || !cases.IsMap()) Fail(file_label, root.Mark(), "cases", "expected a map of cases");
  for (const auto& kv : cases) {
    const std::string name = Text(kv.first, file_label, "cases");
    if (!kv.second.IsMap())
      Fail(file_label, kv.second.Mark(), "cases." + name, "expected a map of metrics");
    std::map<std::string, double>& metrics = b.cases[name];
    for (const auto& m : kv.second) {
      const std::string metric = Text(m.first, file_label, "cases." + name);
      const std::string key = "cases." + name + "." + metric;
      if (!metrics.emplace(metric, Number(m.second, file_label, key)).second)
        Fail(file_label, m.first.Mark(), key, "duplicate metric");
    }
  }
  return b;
}

Baseline LoadBaselineFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    InputLocation where;
    where.file = path;
    throw InputError(where,
                     "no baseline to compare with (cannot open the file); run with --update to "
                     "write it from this build, then review and commit it");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return LoadBaselineString(text.str(), path);
}

void WriteBaselineFile(const std::string& path, const Baseline& b) {
  const std::filesystem::path p(path);
  RunOutputDir dir(p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path());
  dir.Add(p.filename().string(), BaselineJson(b));
  dir.Commit();
}

}  // namespace awdsim
