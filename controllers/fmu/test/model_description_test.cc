#include "controllers/fmu/model_description.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.h"

namespace awdsim::fmu {
namespace {

using ::testing::HasSubstr;

const char* kMinimal = R"(<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <CoSimulation modelIdentifier="mid"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="7" causality="input"><Real start="1.5e3"/></ScalarVariable>
    <ScalarVariable name="on" valueReference="7" causality="output"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="4294967295" causality="parameter" variability="fixed"><Integer start="-3"/></ScalarVariable>
    <ScalarVariable name="s" valueReference="1"><String/></ScalarVariable>
    <ScalarVariable name="q" valueReference="2" causality="parameter"><Real start="NaN"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
)";

InputError RefusalOf(const std::string& xml) {
  try {
    ParseModelDescription(xml, "t.fmu");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << xml;
  return InputError({}, "");
}

std::string With(const std::string& from, const std::string& to) {
  std::string s = kMinimal;
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(ModelDescription, ReadsTheAttributesAwdsimUses) {
  const ModelDescription md = ParseModelDescription(kMinimal, "t.fmu");
  EXPECT_EQ(md.fmi_version, "2.0");
  EXPECT_EQ(md.guid, "{g}");
  EXPECT_EQ(md.model_identifier, "mid");
  ASSERT_EQ(md.variables.size(), 5u);
  const ScalarVariable& x = md.variables[0];
  EXPECT_EQ(x.name, "x");
  EXPECT_EQ(x.value_reference, 7u);
  EXPECT_EQ(x.causality, Causality::kInput);
  EXPECT_EQ(x.variability, "continuous");  // the standard's default
  EXPECT_EQ(x.type, VariableType::kReal);
  EXPECT_TRUE(x.has_start);
  EXPECT_EQ(x.start, 1.5e3);
  EXPECT_EQ(x.line, 5);
  EXPECT_EQ(md.variables[1].type, VariableType::kBoolean);
  EXPECT_EQ(md.variables[1].start, 1.0);
  EXPECT_EQ(md.variables[2].value_reference, 4294967295u);  // the largest fmi2ValueReference
  EXPECT_EQ(md.variables[2].type, VariableType::kInteger);
  EXPECT_EQ(md.variables[2].start, -3.0);
  EXPECT_EQ(md.variables[3].causality, Causality::kOther);  // default "local"
  EXPECT_EQ(md.variables[3].causality_text, "local");
  EXPECT_EQ(md.variables[3].type, VariableType::kOther);
  EXPECT_EQ(md.variables[3].type_text, "String");
  EXPECT_TRUE(std::isnan(md.variables[4].start));
  EXPECT_EQ(md.Find("n"), &md.variables[2]);
  EXPECT_EQ(md.Find("nope"), nullptr);
}

TEST(ModelDescription, BadXmlNamesLineAndColumn) {
  // line 3 lacks the closing quote of modelIdentifier: the parser stops inside that line
  const InputError e = RefusalOf(With("modelIdentifier=\"mid\"/>", "modelIdentifier=\"mid/>"));
  EXPECT_EQ(e.where().file, "t.fmu:modelDescription.xml");
  EXPECT_EQ(e.where().key, "controller.fmu");
  EXPECT_GE(e.where().line, 3);
  EXPECT_THAT(e.problem(), HasSubstr("bad XML"));
  // not XML at all
  EXPECT_EQ(RefusalOf("PK\x03\x04 garbage").where().line, 1);
}

TEST(ModelDescription, RefusesWhatIsNotAnFmi2CoSimulationDescription) {
  EXPECT_THAT(
      RefusalOf(With("fmiModelDescription fmiVersion", "fmiModelDescriptio fmiVersion")).problem(),
      HasSubstr("bad XML"));  // start and end tags no longer match
  EXPECT_THAT(RefusalOf(With("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"")).problem(),
              HasSubstr("fmiVersion is '1.0'"));
  EXPECT_THAT(RefusalOf(With("fmiVersion=\"2.0\"", "")).problem(),
              HasSubstr("attribute fmiVersion is missing"));
  EXPECT_THAT(RefusalOf(With("guid=\"{g}\"", "")).problem(), HasSubstr("attribute guid"));
  EXPECT_THAT(RefusalOf(With("<CoSimulation modelIdentifier=\"mid\"/>", "")).problem(),
              HasSubstr("no CoSimulation element"));
  EXPECT_THAT(RefusalOf(With("modelIdentifier=\"mid\"", "modelIdentifier=\"../mid\"")).problem(),
              HasSubstr("must not contain '/'"));
  EXPECT_THAT(RefusalOf(With("valueReference=\"7\" causality=\"input\"",
                             "valueReference=\"-7\" causality=\"input\""))
                  .problem(),
              HasSubstr("valueReference '-7' is not an unsigned integer"));
  EXPECT_THAT(RefusalOf(With("<Real start=\"1.5e3\"/>", "<Real start=\"fast\"/>")).problem(),
              HasSubstr("start 'fast' is not a number"));
  EXPECT_THAT(RefusalOf(With("name=\"on\"", "name=\"x\"")).problem(),
              HasSubstr("duplicate ScalarVariable name 'x'"));
  const InputError no_type = RefusalOf(With("<String/>", ""));
  EXPECT_THAT(no_type.problem(), HasSubstr("'s' has no type element"));
  EXPECT_EQ(no_type.where().line, 8);
}

}  // namespace
}  // namespace awdsim::fmu
