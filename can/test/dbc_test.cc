// The strict DBC reader: the shipped file as written, and every kind of refusal with its line.

#include "can/dbc.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "can/can_bus.h"
#include "common/input_error.h"

namespace awdsim {
namespace {

using ::testing::HasSubstr;

constexpr const char* kHead =
    "VERSION \"\"\n"  // line 1
    "NS_ :\n"         // 2
    "\tCM_\n"         // 3
    "BS_:\n"          // 4
    "BU_: ABS ECU\n"  // 5
    "\n";             // 6; the body starts on line 7

void ExpectRefused(const std::string& body, int line, const std::string& text) {
  try {
    ParseDbc(kHead + body, "t.dbc");
    FAIL() << "accepted:\n" << body;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "t.dbc");
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(text));
    EXPECT_EQ(std::string(e.what()).rfind("t.dbc:" + std::to_string(line) + ":", 0), 0u)
        << e.what();
  }
}

TEST(Dbc, ReadsTheShippedFile) {
  const DbcFile dbc = LoadDbcFile(DefaultDbcFile());
  ASSERT_EQ(dbc.messages.size(), 4u);
  EXPECT_EQ(dbc.nodes, (std::vector<std::string>{"ABS", "ECM", "HALDEX"}));
  const DbcMessage* abs = dbc.FindMessage("ABS_1");
  ASSERT_NE(abs, nullptr);
  EXPECT_EQ(abs->id, 0x1A0u);
  EXPECT_EQ(abs->dlc, 8);
  EXPECT_EQ(abs->sender, "ABS");
  EXPECT_EQ(abs->cycle_time_ms, 10);
  ASSERT_EQ(abs->signals.size(), 4u);
  const DbcSignal& v = abs->signals[0];
  EXPECT_EQ(v.name, "VehicleSpeed");
  EXPECT_EQ(v.start_bit, 0);
  EXPECT_EQ(v.length, 16);
  EXPECT_EQ(v.byte_order, ByteOrder::kIntel);
  EXPECT_FALSE(v.is_signed);
  EXPECT_EQ(v.factor, 0.01);
  EXPECT_EQ(v.maximum, 655.35);
  EXPECT_EQ(v.unit, "km/h");
  EXPECT_EQ(v.receivers, std::vector<std::string>{"HALDEX"});
  EXPECT_THAT(v.comment, HasSubstr("0.01 km/h"));
  const DbcMessage* ecm = dbc.FindMessage("ECM_1");
  ASSERT_NE(ecm, nullptr);
  EXPECT_EQ(ecm->signals[0].byte_order, ByteOrder::kMotorola);
  EXPECT_TRUE(ecm->signals[0].is_signed);
  EXPECT_EQ(ecm->signals[0].factor, 0.5);
  for (const DbcMessage& m : dbc.messages) EXPECT_EQ(m.cycle_time_ms, 10) << m.name;
  CheckBusDbc(dbc);  // holds every bus signal in units the bus converts
}

TEST(Dbc, AttributeDefaultAppliesWhereNoValueIsGiven) {
  const DbcFile dbc = ParseDbc(std::string(kHead) +
                                   "BO_ 1 A: 8 ABS\n"
                                   " SG_ X : 0|8@1+ (1,0) [0|0] \"\" ECU\n"
                                   "BO_ 2 B: 2 ABS\n"
                                   "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 1000;\n"
                                   "BA_DEF_DEF_ \"GenMsgCycleTime\" 100;\n"
                                   "BA_ \"GenMsgCycleTime\" BO_ 1 20;\n",
                               "t.dbc");
  EXPECT_EQ(dbc.messages[0].cycle_time_ms, 20);
  EXPECT_EQ(dbc.messages[1].cycle_time_ms, 100);
}

TEST(Dbc, RefusesWithFileAndLine) {
  const std::string bo = "BO_ 416 M: 8 ABS\n";  // line 7
  ExpectRefused(bo + " SG_ X : 60|8@1+ (1,0) [0|0] \"\" ECU\n", 8, "does not fit the 8 data bytes");
  ExpectRefused("BO_ 416 M: 2 ABS\n SG_ X : 16|1@1+ (1,0) [0|0] \"\" ECU\n", 8,
                "does not fit the 2 data bytes");
  ExpectRefused(bo + " SG_ X : 0|8@1+ (1,0) [0|0] \"\" ECU\n SG_ Y : 7|2@1+ (1,0) [0|0] \"\" ECU\n",
                9, "overlaps another signal");
  ExpectRefused(bo + " SG_ X : 0|8@1+ (1,0) [0|0] \"\" ECU\n SG_ X : 8|8@1+ (1,0) [0|0] \"\" ECU\n",
                9, "signal name 'X' is already used");
  ExpectRefused("BO_ 416 M: 8 GEARBOX\n", 7, "sender 'GEARBOX' is not a node of BU_");
  ExpectRefused(bo + " SG_ X : 0|8@1+ (1,0) [0|0] \"\" TCM\n", 8, "receiver 'TCM'");
  ExpectRefused(bo + "BO_ 416 N: 8 ABS\n", 8, "message id 416 is already used by 'M' (line 7)");
  ExpectRefused("BO_ 2048 M: 8 ABS\n", 7, "standard ids are 11 bits");
  ExpectRefused("BO_ 1 M: 9 ABS\n", 7, "the message length (DLC) 9 is out of range [0, 8]");
  ExpectRefused(bo + " SG_ X M : 0|8@1+ (1,0) [0|0] \"\" ECU\n", 8, "multiplexed signals");
  ExpectRefused(bo + " SG_ X : 0|8@2+ (1,0) [0|0] \"\" ECU\n", 8, "byte order");
  ExpectRefused(bo + " SG_ X : 0|8@1* (1,0) [0|0] \"\" ECU\n", 8, "expected the sign '+'");
  ExpectRefused(bo + " SG_ X : 0|8@1+ (0,0) [0|0] \"\" ECU\n", 8, "the factor must not be 0");
  ExpectRefused(bo + " SG_ X : 0|8@1+ (1,0) [5|2] \"\" ECU\n", 8, "minimum is above maximum");
  ExpectRefused(bo + " SG_ X : 0|4@1+ (1,0) [20|30] \"\" ECU\n", 8, "holds no raw value");
  ExpectRefused(bo + " SG_ X : 0|60@1+ (1,0) [0|0] \"\" ECU\n", 8, "up to 52 bits");
  ExpectRefused(bo + " SG_ X : 0|8@1+ (1,0) [0|0] \"\" \n", 9, "expected a receiving node");
  ExpectRefused(bo + " SG_ X : 0|8@1+ (1,0 [0|0] \"\" ECU\n", 8, "expected ')' after the offset");
  ExpectRefused(bo + " SG_ X : 0|8@1+ (1.2.3,0) [0|0] \"\" ECU\n", 8, "expected ','");
  ExpectRefused(" SG_ X : 0|8@1+ (1,0) [0|0] \"\" ECU\n", 7, "SG_ outside a message");
  ExpectRefused("CM_ \"never closed;\n\n", 7, "is not closed");
  ExpectRefused(bo + "CM_ SG_ 416 Y \"no such signal\";\n", 8, "message 'M' has no signal 'Y'");
  ExpectRefused(bo + "CM_ BO_ 417 \"no such message\";\n", 8, "no message with id 417");
  ExpectRefused(bo + "CM_ BO_ 416 \"missing semicolon\"\nBO_ 1 N: 8 ABS\n", 9,
                "expected ';' at the end of the comment");
  ExpectRefused(bo + "BA_ \"GenMsgCycleTime\" BO_ 416 10;\n", 8, "has no BA_DEF_ before it");
  ExpectRefused(bo + "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 100;\nBA_ \"GenMsgCycleTime\" BO_ 416 "
                     "500;\n",
                9, "out of range [0, 100]");
  ExpectRefused("BA_DEF_ BO_ \"Name\" STRING ;\n", 7, "INT attributes only");
  ExpectRefused("BA_DEF_ SG_ \"Name\" INT 0 1;\n", 7, "message attributes only");
  ExpectRefused(bo + "VAL_ 416 X 0 \"off\" 1 \"on\";\n", 8, "'VAL_' is not in the DBC subset");
  ExpectRefused("garbage\n", 7, "expected a DBC keyword");
  ExpectRefused("BO_ 1 M: 8 ABS\n\x01\n", 8, "byte 0x01");
}

TEST(Dbc, RefusesAMissingHeaderAndFile) {
  try {
    ParseDbc("VERSION \"\"\nBU_: A\n", "h.dbc");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_THAT(e.what(), HasSubstr("expected BS_"));
  }
  try {
    LoadDbcFile("/nonexistent/x.dbc");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/x.dbc: cannot open the DBC file"));
  }
}

TEST(Dbc, BusCheckNamesTheMissingSignalAndWrongUnit) {
  const std::string ok = std::string(kHead) + "BO_ 1 M: 8 ABS\n";
  try {
    CheckBusDbc(
        ParseDbc(ok + " SG_ VehicleSpeed : 0|16@1+ (0.01,0) [0|0] \"km/h\" ECU\n", "t.dbc"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no signal 'WheelSpeed_FL'"));
  }
  // the shipped file with the vehicle speed in mph: refused at that signal's line
  DbcFile dbc = LoadDbcFile(DefaultDbcFile());
  for (DbcMessage& m : dbc.messages) {
    for (DbcSignal& s : m.signals) {
      if (s.name == "VehicleSpeed") s.unit = "mph";
    }
  }
  try {
    CheckBusDbc(dbc);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, dbc.messages[0].signals[0].line);
    EXPECT_THAT(e.what(), HasSubstr("unit \"mph\"; the bus reads it in \"km/h\" or \"m/s\""));
  }
}

}  // namespace
}  // namespace awdsim
