#include "controllers/fmu/model_description.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "controllers/fmu/fmu_error.h"

namespace awdsim::fmu {
namespace {

constexpr const char* kFileName = "modelDescription.xml";

struct LineColumn {
  int line{1};
  int column{1};
};

LineColumn At(const std::string& text, std::ptrdiff_t offset) {
  LineColumn lc;
  const auto end = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, offset));
  for (std::size_t i = 0; i < end && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++lc.line;
      lc.column = 1;
    } else {
      ++lc.column;
    }
  }
  return lc;
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& fmu_path)
      : text_(text), file_(fmu_path + ":" + kFileName) {}

  ModelDescription Parse() {
    pugi::xml_document doc;
    const pugi::xml_parse_result result = doc.load_buffer(text_.data(), text_.size());
    if (!result) {
      const LineColumn lc = At(text_, result.offset);
      Refuse(file_, kFmuKey,
             std::string("bad XML: ") + result.description() + " (at byte offset " +
                 std::to_string(result.offset) + ")",
             lc.line, lc.column);
    }
    const pugi::xml_node root = doc.document_element();
    if (std::strcmp(root.name(), "fmiModelDescription") != 0) {
      Fail(root, std::string("the root element is '") + root.name() +
                     "', expected 'fmiModelDescription'");
    }
    ModelDescription md;
    md.fmi_version = root.attribute("fmiVersion").as_string();
    if (md.fmi_version != "2.0") {
      Fail(root, root.attribute("fmiVersion")
                     ? "fmiVersion is '" + md.fmi_version + "'; awdsim imports FMI 2.0 FMUs only"
                     : std::string("attribute fmiVersion is missing; expected \"2.0\""));
    }
    md.guid = Required(root, "guid");
    md.model_name = root.attribute("modelName").as_string();
    const pugi::xml_node cs = root.child("CoSimulation");
    if (!cs) {
      Fail(root, root.child("ModelExchange")
                     ? "no CoSimulation element: this is a Model Exchange FMU; awdsim imports "
                       "Co-Simulation FMUs (the FMU brings its own solver)"
                     : "no CoSimulation element: awdsim imports Co-Simulation FMUs");
    }
    md.model_identifier = Required(cs, "modelIdentifier");
    if (md.model_identifier.find('/') != std::string::npos) {
      Fail(cs, "modelIdentifier '" + md.model_identifier + "' must not contain '/'");
    }
    std::set<std::string> names;
    for (const pugi::xml_node v : root.child("ModelVariables").children("ScalarVariable")) {
      ScalarVariable sv = Variable(v);
      if (!names.insert(sv.name).second) {
        Fail(v, "duplicate ScalarVariable name '" + sv.name + "'");
      }
      md.variables.push_back(std::move(sv));
    }
    return md;
  }

 private:
  [[noreturn]] void Fail(const pugi::xml_node& node, const std::string& problem) const {
    // offset_debug is the element name's first character; report its '<'
    const LineColumn lc = At(text_, node.offset_debug() - 1);
    Refuse(file_, kFmuKey, problem, lc.line, lc.column);
  }

  std::string Required(const pugi::xml_node& node, const char* name) const {
    const pugi::xml_attribute a = node.attribute(name);
    if (!a || *a.value() == '\0') {
      Fail(node, std::string("element ") + node.name() + ": attribute " + name + " is missing");
    }
    return a.value();
  }

  ScalarVariable Variable(const pugi::xml_node& v) const {
    ScalarVariable sv;
    sv.name = Required(v, "name");
    sv.line = At(text_, v.offset_debug()).line;
    const std::string vr = Required(v, "valueReference");
    char* end = nullptr;
    errno = 0;
    const unsigned long parsed = std::strtoul(vr.c_str(), &end, 10);
    if (*end != '\0' || errno != 0 || vr.front() == '-' || parsed > 0xffffffffUL) {
      Fail(v, "ScalarVariable '" + sv.name + "': valueReference '" + vr +
                  "' is not an unsigned integer");
    }
    sv.value_reference = static_cast<unsigned>(parsed);
    sv.causality_text = v.attribute("causality") ? v.attribute("causality").value() : "local";
    sv.variability = v.attribute("variability") ? v.attribute("variability").value() : "continuous";
    if (sv.causality_text == "input") sv.causality = Causality::kInput;
    if (sv.causality_text == "output") sv.causality = Causality::kOutput;
    if (sv.causality_text == "parameter") sv.causality = Causality::kParameter;
    // the type is the first child element (Real, Integer, Boolean, String, Enumeration)
    const pugi::xml_node t = v.find_child([](const pugi::xml_node& n) {
      return n.type() == pugi::node_element && std::strcmp(n.name(), "Annotations") != 0;
    });
    if (!t) Fail(v, "ScalarVariable '" + sv.name + "' has no type element (Real, Integer, ...)");
    sv.type_text = t.name();
    if (sv.type_text == "Real") sv.type = VariableType::kReal;
    if (sv.type_text == "Integer") sv.type = VariableType::kInteger;
    if (sv.type_text == "Boolean") sv.type = VariableType::kBoolean;
    const pugi::xml_attribute start = t.attribute("start");
    if (start && sv.type != VariableType::kOther) {
      sv.has_start = true;
      const std::string s = start.value();
      if (sv.type == VariableType::kBoolean) {
        if (s != "true" && s != "false" && s != "1" && s != "0") {
          Fail(t, "ScalarVariable '" + sv.name + "': Boolean start '" + s + "' is not true/false");
        }
        sv.start = s == "true" || s == "1" ? 1.0 : 0.0;
      } else {
        errno = 0;
        sv.start = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || errno == ERANGE) {
          Fail(t, "ScalarVariable '" + sv.name + "': start '" + s + "' is not a number");
        }
      }
    }
    return sv;
  }

  const std::string& text_;
  std::string file_;
};

}  // namespace

const ScalarVariable* ModelDescription::Find(const std::string& name) const {
  for (const ScalarVariable& v : variables) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

ModelDescription ParseModelDescription(const std::string& xml_text, const std::string& fmu_path) {
  return Parser(xml_text, fmu_path).Parse();
}

ModelDescription LoadModelDescription(const std::string& root, const std::string& fmu_path) {
  const std::filesystem::path file = std::filesystem::path(root) / kFileName;
  std::ifstream in(file, std::ios::binary);
  if (!in) Refuse(fmu_path, kFmuKey, std::string("the archive has no ") + kFileName);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ParseModelDescription(text, fmu_path);
}

}  // namespace awdsim::fmu
