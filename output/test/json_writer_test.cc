#include "output/json_writer.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace awdsim {
namespace {

using Limits = std::numeric_limits<double>;

TEST(JsonWriter, PrettyPrintsNestedDocumentInInsertionOrder) {
  JsonWriter w;
  w.BeginObject();
  w.Key("zeta");  // insertion order, not sorted
  w.Number(1.5);
  w.Key("name");
  w.String("step");
  w.Key("steps");
  w.BeginArray();
  w.BeginObject();
  w.Key("ok");
  w.Bool(true);
  w.Key("count");
  w.Integer(-42);
  w.EndObject();
  w.Null();
  w.EndArray();
  w.Key("empty_object");
  w.BeginObject();
  w.EndObject();
  w.Key("empty_array");
  w.BeginArray();
  w.EndArray();
  w.EndObject();
  ASSERT_TRUE(w.complete());
  EXPECT_EQ(w.str(),
            "{\n"
            "  \"zeta\": 1.5,\n"
            "  \"name\": \"step\",\n"
            "  \"steps\": [\n"
            "    {\n"
            "      \"ok\": true,\n"
            "      \"count\": -42\n"
            "    },\n"
            "    null\n"
            "  ],\n"
            "  \"empty_object\": {},\n"
            "  \"empty_array\": []\n"
            "}\n");
}

TEST(JsonWriter, EscapesQuotesBackslashesAndControlCharacters) {
  JsonWriter w;
  w.BeginObject();
  w.Key("k\"ey");
  w.String(std::string("a\"b\\c/\b\f\n\r\t\x01\x1f\x7f", 14) + std::string(1, '\0') + "\xc3\xa9");
  w.EndObject();
  EXPECT_EQ(
      w.str(),
      "{\n  \"k\\\"ey\": \"a\\\"b\\\\c/\\b\\f\\n\\r\\t\\u0001\\u001f\x7f\\u0000\xc3\xa9\"\n}\n");
}

TEST(JsonWriter, NonFiniteNumbersAreNull) {
  JsonWriter w;
  w.BeginArray();
  w.Number(Limits::quiet_NaN());
  w.Number(Limits::infinity());
  w.Number(-Limits::infinity());
  w.EndArray();
  EXPECT_EQ(w.str(), "[\n  null,\n  null,\n  null\n]\n");
}

TEST(JsonWriter, NumbersAreShortestRoundTrip) {
  JsonWriter w;
  w.BeginArray();
  for (double v : {0.1, -0.0, 1e-300, 5e-324, 1e21, 2.0, 1.0 / 3.0}) w.Number(v);
  w.EndArray();
  EXPECT_EQ(w.str(),
            "[\n  0.1,\n  -0,\n  1e-300,\n  5e-324,\n  1e+21,\n  2,\n  0.3333333333333333\n]\n");
}

TEST(JsonWriter, ScalarDocument) {
  JsonWriter w;
  EXPECT_FALSE(w.complete());
  w.String("x");
  EXPECT_EQ(w.str(), "\"x\"\n");
}

TEST(JsonWriterDeathTest, MisuseAborts) {
  EXPECT_DEATH(
      {
        JsonWriter w;
        w.BeginObject();
        w.Number(1.0);
      },
      "needs a Key");
  EXPECT_DEATH(
      {
        JsonWriter w;
        w.BeginArray();
        w.Key("x");
      },
      "Key outside an object");
  EXPECT_DEATH(
      {
        JsonWriter w;
        w.BeginObject();
        w.EndArray();
      },
      "EndArray without an open array");
  EXPECT_DEATH(
      {
        JsonWriter w;
        w.BeginObject();
        w.Key("x");
        w.EndObject();
      },
      "Key without its value");
  EXPECT_DEATH(
      {
        JsonWriter w;
        w.BeginObject();
        (void)w.str();
      },
      "not.*complete|before the document is complete");
  EXPECT_DEATH(
      {
        JsonWriter w;
        w.Null();
        w.Null();
      },
      "only one top-level value");
}

}  // namespace
}  // namespace awdsim
