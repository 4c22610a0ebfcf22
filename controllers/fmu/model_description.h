#pragma once
/// @file
/// ModelDescription: what awdsim reads from an FMU's modelDescription.xml (FMI 2.0 ch. 2.2):
/// the FMI version, the GUID, the Co-Simulation model identifier (the binary's name) and the
/// scalar variables with their value reference, causality, variability, type and start value.
/// Everything else in the file is ignored.

#include <string>
#include <vector>

namespace awdsim::fmu {

enum class VariableType { kReal, kInteger, kBoolean, kOther };
enum class Causality { kInput, kOutput, kParameter, kOther };

struct ScalarVariable {
  std::string name;
  unsigned value_reference{0};
  Causality causality{Causality::kOther};
  std::string causality_text;  ///< as written (default "local")
  std::string variability;     ///< as written (default "continuous")
  VariableType type{VariableType::kOther};
  std::string type_text;  ///< the type element's name: Real, Integer, Boolean, String, ...
  bool has_start{false};
  double start{0.0};  ///< Real/Integer start; Boolean: 1 or 0
  int line{0};        ///< line of the ScalarVariable element in modelDescription.xml
};

struct ModelDescription {
  std::string fmi_version;
  std::string guid;
  std::string model_name;
  std::string model_identifier;  ///< CoSimulation/@modelIdentifier
  std::vector<ScalarVariable> variables;

  /// The variable with this name, or nullptr.
  const ScalarVariable* Find(const std::string& name) const;
};

/// Parses xml_text, the content of `<fmu_path>`'s modelDescription.xml. Throws InputError at
/// `controller.fmu` (file `<fmu_path>:modelDescription.xml`, with line and column where the
/// parser gives them) for bad XML, a root that is not fmiModelDescription, fmiVersion other
/// than 2.0, no CoSimulation element, or a malformed ScalarVariable.
ModelDescription ParseModelDescription(const std::string& xml_text, const std::string& fmu_path);

/// Reads and parses `<root>/modelDescription.xml`; refuses a missing file.
ModelDescription LoadModelDescription(const std::string& root, const std::string& fmu_path);

}  // namespace awdsim::fmu
