#pragma once
// Helpers shared by the scenario loader tests: exact comparison of two scenarios over every
// registered field, and assertions on an InputError's location and message.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "common/input_error.h"
#include "scenarios/scenario_fields.h"
#include "scenarios/scenario_loader.h"

namespace awdsim::test {

// the smallest car file that runs: only the keys without a default
inline constexpr const char* kMinimalVehicle =
    "name: car_80kmh\n"                                // line 1
    "kind: vehicle\n"                                  // line 2
    "duration_s: 4\n"                                  // line 3
    "driver:\n"                                        // line 4
    "  initial_speed_m_s: 22.22222222222222\n"         // line 5
    "controller:\n"                                    // line 6
    "  type: open_loop\n"                              // line 7
    "  stiffness_schedule: [[0, 1e12], [1, 3e12]]\n";  // line 8

inline constexpr const char* kMinimalVehiclePi =
    "name: car_pi\n"
    "kind: vehicle\n"
    "duration_s: 4\n"
    "driver: {initial_speed_m_s: 20}\n"
    "controller:\n"
    "  type: pi\n"
    "  pressure_setpoint_schedule: [[0, 3e6], [2, 5e6]]\n"
    "  gain_s_m3: 2.5e6\n"
    "  integral_time_s: 0.1\n";

// the shipped TNO tyre file, by its absolute path in the source tree
inline std::string SourceTyreFile() {
  return std::string(AWDSIM_SOURCE_DIR) + "/tyres/data/TNO_car205_60R15.tir";
}

// the bits of every registered field, so two scenarios compare exactly (NaN == NaN, -0 != 0)
inline std::vector<std::uint64_t> Bits(const Scenario& s) {
  std::vector<std::uint64_t> out;
  auto rows = [&out](const auto& table) {
    out.push_back(table.size());
    for (const auto& row : table) {
      for (double x : row) out.push_back(std::bit_cast<std::uint64_t>(x));
    }
  };
  for (const FieldSpec& f : ScenarioFields()) {
    std::visit(
        [&](const auto& access) {
          using T = std::remove_cvref_t<decltype(access.get(s))>;
          const T& v = access.get(s);
          if constexpr (std::is_same_v<T, double>) {
            out.push_back(std::bit_cast<std::uint64_t>(v));
          } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, bool> ||
                               std::is_enum_v<T>) {
            out.push_back(static_cast<std::uint64_t>(v));
          } else if constexpr (std::is_same_v<T, std::string>) {
            out.push_back(std::hash<std::string>{}(v));
          } else if constexpr (std::is_same_v<T, Schedule>) {
            rows(v.points);
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            out.push_back(v.size());
            for (double x : v) out.push_back(std::bit_cast<std::uint64_t>(x));
          } else if constexpr (std::is_same_v<T, NumberMap>) {
            out.push_back(v.size());
            for (const auto& [name, x] : v) {
              out.push_back(std::hash<std::string>{}(name));
              out.push_back(std::bit_cast<std::uint64_t>(x));
            }
          } else if constexpr (std::is_same_v<T, NameMap>) {
            out.push_back(v.size());
            for (const auto& [name, x] : v) {
              out.push_back(std::hash<std::string>{}(name));
              out.push_back(std::hash<std::string>{}(x));
            }
          } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            out.push_back(v.size());
            for (const std::string& name : v) out.push_back(std::hash<std::string>{}(name));
          } else {
            rows(v);
          }
        },
        f.access);
  }
  return out;
}

// every registered field equal, bit for bit; names the first that differs
inline void ExpectSameFields(const Scenario& a, const Scenario& b) {
  for (const FieldSpec& f : ScenarioFields()) {
    EXPECT_EQ(FormatFieldValue(f, a), FormatFieldValue(f, b)) << f.key;
  }
  EXPECT_EQ(Bits(a), Bits(b));
}

inline InputError LoadError(const std::string& yaml,
                            const std::vector<std::string>& overrides = {}) {
  try {
    LoadScenarioString(yaml, "t.yaml", overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return InputError({}, "none");
}

// asserts file:line:col, key and a piece of the message
inline void ExpectError(const std::string& yaml, int line, int column, const std::string& key,
                        const std::string& text, const std::vector<std::string>& overrides = {}) {
  SCOPED_TRACE(yaml);
  const InputError e = LoadError(yaml, overrides);
  EXPECT_EQ(e.where().line, line) << e.what();
  EXPECT_EQ(e.where().column, column) << e.what();
  EXPECT_EQ(e.where().key, key) << e.what();
  EXPECT_THAT(e.what(), ::testing::HasSubstr(text));
  const std::string what = e.what();
  EXPECT_EQ(what.find('\n'), std::string::npos) << "message must be one line: " << what;
}

}  // namespace awdsim::test
