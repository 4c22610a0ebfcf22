#pragma once
/// @file
/// The scenario field registry: every scenario key, once. Each entry names the key by its
/// dotted path (exactly the C++ member path in Scenario, e.g. `coupling.elasticity_Pa_m3`),
/// its type, unit, valid range, requirement and cross-field rules, a one-line meaning and an
/// accessor into Scenario. The loader, the resolved-YAML dump, `--set` and `awdsim keys` are
/// all driven by this one list; defaults are never repeated here, they are read from a
/// default-constructed Scenario (the in-class defaults of the structs).
///
/// The registry is immutable after its first (thread-safe) construction, so any number of
/// threads may load scenarios at once.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "scenarios/scenario.h"

namespace awdsim {

enum class FieldType { kDouble, kInt, kBool, kString, kSchedule };

/// Typed access to one member of Scenario (both a mutable and a const view).
template <class T>
struct FieldAccess {
  T& (*mut)(Scenario&);
  const T& (*get)(const Scenario&);
};

using AnyFieldAccess = std::variant<FieldAccess<double>, FieldAccess<int>, FieldAccess<bool>,
                                    FieldAccess<std::string>, FieldAccess<Schedule>>;

/// One end of a valid range.
struct Bound {
  double value;
  bool inclusive;
};

/// When a key must be given.
struct Requirement {
  enum class Kind {
    kOptional,  ///< has a usable default (NaN doubles: "unset", see unset_meaning)
    kAlways,    ///< must be given (its in-class default is NaN / empty)
    kWhen,      ///< must be given when the string key `selector` has the value `value`
  };
  Kind kind{Kind::kOptional};
  std::string_view selector;  ///< kWhen: key of a string field, e.g. "controller.type"
  std::string_view value;     ///< kWhen: the selector value that needs this key, e.g. "pi"
};

/// A relation to another numeric key, checked after the whole scenario is loaded.
struct Relation {
  enum class Kind {
    kNone,
    kGreaterThan,     ///< this > other
    kLessThan,        ///< this < other
    kAtMost,          ///< this <= other
    kSumNotNegative,  ///< other + this >= 0 (an offset that must not make other negative)
  };
  Kind kind{Kind::kNone};
  std::string_view other;  ///< dotted key of the other field
};

struct FieldSpec {
  std::string_view key;      ///< dotted path, e.g. "coupling.elasticity_Pa_m3"
  FieldType type;            ///< value type
  std::string_view unit;     ///< unit from the key suffix ("Pa/m^3"), "-" if dimensionless
  std::string_view meaning;  ///< one line, with the thesis symbol where there is one
  /// numeric range; for schedules the range of the values (times are always >= 0, increasing)
  std::optional<Bound> min;
  std::optional<Bound> max;
  std::vector<std::string_view> allowed;  ///< string: the allowed values (empty: see charset)
  std::string_view charset;  ///< string: allowed characters as in a regex class, "A-Za-z0-9_.-"
  Requirement requirement;
  Relation relation;
  bool multiple_of_step{false};    ///< rate run on an integer step counter: k·step_s, k >= 1
  std::string_view unset_meaning;  ///< optional NaN double: what "unset" means
  AnyFieldAccess access;

  /// Section of the key ("" for top-level keys, else the part before the first '.').
  std::string_view Section() const;
  /// Key within its section ("elasticity_Pa_m3").
  std::string_view Leaf() const;
  /// Leaf without its unit suffix ("elasticity"), for "did you mean" on a wrong unit.
  std::string_view Stem() const;
  /// Human-readable type: "double", "int", "bool", "string", "schedule".
  std::string_view TypeName() const;
  /// The range as text, e.g. "> 0", "[0, 1)", "{open_loop, pi}", "[A-Za-z0-9_.-]+".
  std::string RangeText() const;
  /// The numeric bounds alone (schedules: of the values), e.g. "> 0", "[0, 1)", "any".
  std::string BoundsText() const;
  /// The cross-field rules as text, e.g. "> coupling.feed_pressure_Pa; multiple of step_s".
  std::string RulesText() const;
  /// True if value lies in [min, max] with the bounds' inclusiveness.
  bool InRange(double value) const;
};

/// Every scenario key in file order (top level, then coupling, bench, controller, solver,
/// output). Built once; immutable.
const std::vector<FieldSpec>& ScenarioFields();

/// The field with this dotted key, or nullptr.
const FieldSpec* FindField(std::string_view key);

/// The section names in order ("coupling", "bench", ...), without the top level.
const std::vector<std::string_view>& ScenarioSections();

/// Shortest decimal text that reads back as exactly `value` (std::to_chars shortest form).
std::string FormatDouble(double value);

/// The field's value in `s` as YAML text (doubles round-trip exact, strings double-quoted,
/// schedules as a flow sequence of pairs). An unset optional NaN double gives "".
std::string FormatFieldValue(const FieldSpec& field, const Scenario& s);

/// The default of the field as shown by `awdsim keys`: the in-class default, "required",
/// "required if controller.type=pi", or "unset".
std::string DefaultText(const FieldSpec& field);

}  // namespace awdsim
