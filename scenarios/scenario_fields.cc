#include "scenarios/scenario_fields.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <type_traits>
#include <utility>

namespace awdsim {
namespace {

// unit suffixes of key names, longest match first; the unit is read off the key so that the
// name and the `awdsim keys` column cannot disagree
constexpr std::array<std::pair<std::string_view, std::string_view>, 14> kUnitSuffixes{{
    {"_Pa_s_m3", "Pa*s/m^3"},
    {"_Pa_m3", "Pa/m^3"},
    {"_m3_rad", "m^3/rad"},
    {"_rad_s", "rad/s"},
    {"_s_m3", "s/m^3"},
    {"_per_rev", "1/rev"},
    {"_degC", "degC"},
    {"_1_K", "1/K"},
    {"_m2", "m^2"},
    {"_Pa", "Pa"},
    {"_Nm", "Nm"},
    {"_V", "V"},
    {"_m", "m"},
    {"_s", "s"},
}};

// the unit suffix the key ends with, and its unit; {"", "-"} for a dimensionless key
std::pair<std::string_view, std::string_view> UnitSuffix(std::string_view key) {
  for (const auto& [suffix, unit] : kUnitSuffixes) {
    if (key.size() > suffix.size() && key.substr(key.size() - suffix.size()) == suffix) {
      return {suffix, unit};
    }
  }
  return {"", "-"};
}

std::string_view UnitFromKey(std::string_view key) { return UnitSuffix(key).second; }

template <class T>
constexpr FieldType TypeOf() {
  if constexpr (std::is_same_v<T, double>) {
    return FieldType::kDouble;
  } else if constexpr (std::is_same_v<T, int>) {
    return FieldType::kInt;
  } else if constexpr (std::is_same_v<T, bool>) {
    return FieldType::kBool;
  } else if constexpr (std::is_same_v<T, std::string>) {
    return FieldType::kString;
  } else {
    static_assert(std::is_same_v<T, Schedule>, "unsupported scenario field type");
    return FieldType::kSchedule;
  }
}

// fluent construction of one registry entry
class Entry {
 public:
  template <class T>
  Entry(std::string_view key, FieldAccess<T> access, std::string_view meaning) {
    spec_.key = key;
    spec_.type = TypeOf<T>();
    spec_.unit = UnitFromKey(key);
    spec_.meaning = meaning;
    spec_.access = access;
  }
  Entry& Above(double v) { return Min(v, false); }
  Entry& AtLeast(double v) { return Min(v, true); }
  Entry& Below(double v) { return Max(v, false); }
  Entry& AtMost(double v) { return Max(v, true); }
  Entry& Unit(std::string_view unit) {
    spec_.unit = unit;
    return *this;
  }
  Entry& OneOf(std::vector<std::string_view> allowed) {
    spec_.allowed = std::move(allowed);
    return *this;
  }
  Entry& Charset(std::string_view charset) {
    spec_.charset = charset;
    return *this;
  }
  Entry& Required() {
    spec_.requirement = {Requirement::Kind::kAlways, {}, {}};
    return *this;
  }
  Entry& RequiredWhen(std::string_view selector, std::string_view value) {
    spec_.requirement = {Requirement::Kind::kWhen, selector, value};
    return *this;
  }
  Entry& GreaterThan(std::string_view other) {
    spec_.relation = {Relation::Kind::kGreaterThan, other};
    return *this;
  }
  Entry& NotAbove(std::string_view other) {
    spec_.relation = {Relation::Kind::kAtMost, other};
    return *this;
  }
  Entry& Before(std::string_view other) {
    spec_.relation = {Relation::Kind::kLessThan, other};
    return *this;
  }
  Entry& KeepsNonNegative(std::string_view other) {
    spec_.relation = {Relation::Kind::kSumNotNegative, other};
    return *this;
  }
  Entry& MultipleOfStep() {
    spec_.multiple_of_step = true;
    return *this;
  }
  Entry& Unset(std::string_view meaning) {
    spec_.unset_meaning = meaning;
    return *this;
  }
  FieldSpec Build() && { return std::move(spec_); }

 private:
  Entry& Min(double v, bool inclusive) {
    spec_.min = Bound{v, inclusive};
    return *this;
  }
  Entry& Max(double v, bool inclusive) {
    spec_.max = Bound{v, inclusive};
    return *this;
  }
  FieldSpec spec_;
};

// the key is the stringised member path, so key and C++ field name cannot drift apart
#define AWDSIM_FIELD(member)                                                                   \
#member, FieldAccess < std::remove_cvref_t < decltype(std::declval <Scenario&>().member)>> { \
    [](Scenario & s) -> auto& { return s.member; }                                             \
    , [](const Scenario& s) -> const auto& { return s.member; }                                \
  }

std::vector<FieldSpec> BuildFields() {
  std::vector<Entry> e;
  // --- top level ---
  e.push_back(Entry(AWDSIM_FIELD(name), "run name (output folder out/<name>/)")
                  .Charset("A-Za-z0-9_.-")
                  .Required());
  e.push_back(Entry(AWDSIM_FIELD(kind), "what is simulated (vehicle follows with the car)")
                  .OneOf({"bench"}));
  e.push_back(Entry(AWDSIM_FIELD(duration_s), "simulated time").Above(0).Required());
  e.push_back(Entry(AWDSIM_FIELD(step_s), "macro step h (thesis rates are multiples of it)")
                  .Above(0)
                  .NotAbove("duration_s"));

  // --- coupling: hydraulics dp/dt = c·(k·|ω| − (p − p_f)/δ) ---
  e.push_back(Entry(AWDSIM_FIELD(coupling.pump_capacity_m3_rad),
                    "k: pump flow per rad of slip (bench pump)")
                  .Above(0));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.elasticity_Pa_m3), "c: pressure rise per m^3 of trapped oil")
          .Above(0));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.feed_pressure_Pa), "p_f: pressure held by the electric feed pump")
          .AtLeast(0));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.initial_pressure_Pa), "p(0): initial oil pressure").AtLeast(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.relief_pressure_Pa), "relief valve cracking pressure")
                  .Above(0)
                  .GreaterThan("coupling.feed_pressure_Pa"));
  e.push_back(Entry(AWDSIM_FIELD(coupling.relief_stiffness_Pa_s_m3),
                    "relief valve: pressure drop per flow above cracking")
                  .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.feed_check_stiffness_Pa_s_m3),
                    "feed check valve: pressure drop per inflow when p < p_f")
                  .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.ideal),
                    "true: every non-ideality off at once (the closed-form model)"));
  e.push_back(Entry(AWDSIM_FIELD(coupling.pump_ripple), "pump flow ripple on/off"));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.pump_ripple_amplitude), "relative pump flow ripple amplitude")
          .AtLeast(0)
          .Below(1));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.pump_ripple_per_rev), "ripple periods per revolution of slip")
          .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.valve_stiffness_open_Pa_s_m3),
                    "delta at needle fully open, at the reference viscosity")
                  .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.valve_stiffness_closed_Pa_s_m3),
                    "delta at needle fully closed, at the reference viscosity")
                  .Above(0)
                  .GreaterThan("coupling.valve_stiffness_open_Pa_s_m3"));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.oil_temperature_degC), "oil temperature (bench: constant)")
          .AtLeast(-40)
          .AtMost(150));
  e.push_back(Entry(AWDSIM_FIELD(coupling.oil_reference_temperature_degC),
                    "temperature of the reference viscosity")
                  .AtLeast(-40)
                  .AtMost(150));
  e.push_back(Entry(AWDSIM_FIELD(coupling.oil_viscosity_coeff_1_K),
                    "b: eta(T)/eta_ref = exp(-b*(T - T_ref))")
                  .AtLeast(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.valve_table_error),
                    "relative stiffness error of the linearisation table")
                  .Above(-0.5)
                  .Below(0.5));
  e.push_back(Entry(AWDSIM_FIELD(coupling.valve_table_limits),
                    "table clamps commands to [table_stiffness_min, table_stiffness_max]"));
  e.push_back(Entry(AWDSIM_FIELD(coupling.table_stiffness_min_Pa_s_m3),
                    "lowest stiffness the valve table gives")
                  .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.table_stiffness_max_Pa_s_m3),
                    "highest stiffness the valve table gives")
                  .Above(0)
                  .GreaterThan("coupling.table_stiffness_min_Pa_s_m3"));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.stepper_steps), "stepper steps over the full needle travel")
          .AtLeast(2));
  e.push_back(Entry(AWDSIM_FIELD(coupling.stepper_step_period_s),
                    "stepper: one step per period (thesis: 1 ms)")
                  .Above(0)
                  .MultipleOfStep());
  e.push_back(Entry(AWDSIM_FIELD(coupling.stepper_rate_limit),
                    "needle moves one step per period (false: at once)"));
  e.push_back(Entry(AWDSIM_FIELD(coupling.stepper_quantisation),
                    "needle sits on whole steps (false: continuous)"));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.clutch_friction_surfaces), "n: number of friction surfaces")
          .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.clutch_piston_area_m2), "A: piston area").Above(0));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.clutch_mean_radius_m), "r_m: mean friction radius").Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.clutch_return_pressure_Pa),
                    "p_ret: piston return-spring pressure")
                  .AtLeast(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.clutch_friction_static),
                    "mu0: clutch friction coefficient at zero slip")
                  .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.clutch_friction_slip_gain),
                    "delta mu: rise of mu with slip (anti-shudder)")
                  .AtLeast(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.clutch_friction_slip_speed_rad_s),
                    "omega_mu: mu = mu0 + delta mu*(1 - exp(-|omega|/omega_mu))")
                  .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.clutch_smoothing_speed_rad_s),
                    "omega_s: tanh regularisation of the torque through zero slip")
                  .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.sensor_range_Pa), "pressure sensor full scale").Above(0));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.sensor_output_max_V), "sensor output at full scale").Above(0));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.amplifier_gain), "non-inverting amplifier gain").Above(0));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.divider_ratio), "input divider of the A/D (5:1)").Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.adc_reference_V), "A/D input full scale").Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.adc_bits), "A/D resolution").AtLeast(1).AtMost(24));
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.adc_period_s), "A/D sample period").Above(0).MultipleOfStep());
  e.push_back(
      Entry(AWDSIM_FIELD(coupling.adc_quantisation), "quantise to adc_bits (false: continuous)"));
  e.push_back(Entry(AWDSIM_FIELD(coupling.filter_time_constant_s),
                    "T_f: digital low-pass 1/(T_f*s + 1) on the pressure reading")
                  .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(coupling.pressure_filter),
                    "low-pass on (false: the calibrated A/D value)"));

  // --- bench ---
  e.push_back(Entry(AWDSIM_FIELD(bench.slip_speed_rad_s),
                    "omega: constant input - output shaft speed of the bench")
                  .AtLeast(0)
                  .RequiredWhen("kind", "bench"));
  e.push_back(Entry(AWDSIM_FIELD(bench.slip_speed_step_rad_s),
                    "delta omega: load-disturbance step added to the slip speed (0: none)")
                  .KeepsNonNegative("bench.slip_speed_rad_s"));
  e.push_back(Entry(AWDSIM_FIELD(bench.slip_speed_step_time_s),
                    "time of the slip speed step (ignored if the step is 0)")
                  .AtLeast(0)
                  .Before("duration_s"));

  // --- controller ---
  e.push_back(Entry(AWDSIM_FIELD(controller.type), "valve controller").OneOf({"open_loop", "pi"}));
  e.push_back(Entry(AWDSIM_FIELD(controller.sample_time_s), "h: controller period (thesis: 10 ms)")
                  .Above(0)
                  .MultipleOfStep());
  e.push_back(Entry(AWDSIM_FIELD(controller.stiffness_schedule),
                    "open loop: commanded stiffness over time, [[time_s, stiffness], ...]")
                  .Unit("[s, Pa*s/m^3]")
                  .Above(0)
                  .RequiredWhen("controller.type", "open_loop"));
  e.push_back(Entry(AWDSIM_FIELD(controller.pressure_setpoint_schedule),
                    "closed loop: pressure set-point over time, [[time_s, pressure], ...]")
                  .Unit("[s, Pa]")
                  .AtLeast(0)
                  .RequiredWhen("controller.type", "pi"));
  e.push_back(Entry(AWDSIM_FIELD(controller.gain_s_m3), "K: PI gain, stiffness per pressure error")
                  .Above(0)
                  .RequiredWhen("controller.type", "pi"));
  e.push_back(Entry(AWDSIM_FIELD(controller.integral_time_s), "Ti: PI integral time")
                  .Above(0)
                  .RequiredWhen("controller.type", "pi"));
  e.push_back(Entry(AWDSIM_FIELD(controller.tracking_time_s),
                    "Tt: anti-windup tracking time (thesis: 30 ms)")
                  .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(controller.stiffness_min_Pa_s_m3),
                    "software lower limit of the stiffness command")
                  .Above(0));
  e.push_back(Entry(AWDSIM_FIELD(controller.stiffness_max_Pa_s_m3),
                    "software upper limit of the stiffness command")
                  .Above(0)
                  .GreaterThan("controller.stiffness_min_Pa_s_m3"));
  e.push_back(Entry(AWDSIM_FIELD(controller.initial_stiffness_Pa_s_m3),
                    "PI integrator's initial value (first command at zero error)")
                  .Above(0)
                  .Unset("controller.stiffness_min_Pa_s_m3"));

  // --- solver ---
  e.push_back(Entry(AWDSIM_FIELD(solver.relative_tolerance), "CVODE rtol").Above(0).AtMost(1e-2));
  e.push_back(
      Entry(AWDSIM_FIELD(solver.pressure_tolerance_Pa), "CVODE atol on pressures").Above(0));
  e.push_back(Entry(AWDSIM_FIELD(solver.max_steps_per_macro_step), "CVODE mxstep per macro step")
                  .AtLeast(1));
  e.push_back(Entry(AWDSIM_FIELD(solver.initial_step_s),
                    "CVODE's first internal step after each restart (an input jump)")
                  .Above(0)
                  .NotAbove("step_s"));

  // --- output ---
  e.push_back(
      Entry(AWDSIM_FIELD(output.decimation), "write every n-th macro step to timeseries.csv")
          .AtLeast(1));
  e.push_back(
      Entry(AWDSIM_FIELD(output.settle_band), "settling band of the step metrics (stepinfo: 2 %)")
          .Above(0)
          .Below(0.5));
  e.push_back(Entry(AWDSIM_FIELD(output.final_window_fraction),
                    "final value: mean over this last part of a step")
                  .Above(0)
                  .AtMost(1));

  std::vector<FieldSpec> fields;
  fields.reserve(e.size());
  for (Entry& entry : e) fields.push_back(std::move(entry).Build());
  return fields;
}

#undef AWDSIM_FIELD

std::string BoundText(double v) { return FormatDouble(v); }

std::string QuoteString(std::string_view v) {
  std::string out = "\"";
  for (char ch : v) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      constexpr std::string_view kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[(static_cast<unsigned char>(ch) >> 4) & 0xf];
      out += kHex[static_cast<unsigned char>(ch) & 0xf];
    } else {
      out += ch;
    }
  }
  out += '"';
  return out;
}

}  // namespace

std::string_view FieldSpec::Section() const {
  const auto dot = key.find('.');
  return dot == std::string_view::npos ? std::string_view{} : key.substr(0, dot);
}

std::string_view FieldSpec::Leaf() const {
  const auto dot = key.find('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

std::string_view FieldSpec::Stem() const {
  const std::string_view leaf = Leaf();
  return leaf.substr(0, leaf.size() - UnitSuffix(leaf).first.size());
}

std::string_view FieldSpec::TypeName() const {
  switch (type) {
    case FieldType::kDouble:
      return "double";
    case FieldType::kInt:
      return "int";
    case FieldType::kBool:
      return "bool";
    case FieldType::kString:
      return "string";
    case FieldType::kSchedule:
      return "schedule";
  }
  return "?";
}

std::string FieldSpec::RangeText() const {
  if (type == FieldType::kBool) return "true | false";
  if (type == FieldType::kString) {
    if (!allowed.empty()) {
      std::string out;
      for (std::string_view a : allowed) {
        if (!out.empty()) out += " | ";
        out += a;
      }
      return out;
    }
    return charset.empty() ? std::string("any") : "[" + std::string(charset) + "]+";
  }
  if (type == FieldType::kSchedule) return "times >= 0 increasing, values " + BoundsText();
  return BoundsText();
}

std::string FieldSpec::BoundsText() const {
  if (min && max) {
    return (min->inclusive ? "[" : "(") + BoundText(min->value) + ", " + BoundText(max->value) +
           (max->inclusive ? "]" : ")");
  }
  if (min) return (min->inclusive ? ">= " : "> ") + BoundText(min->value);
  if (max) return (max->inclusive ? "<= " : "< ") + BoundText(max->value);
  return "any";
}

std::string FieldSpec::RulesText() const {
  std::string out;
  auto add = [&out](const std::string& rule) {
    if (!out.empty()) out += "; ";
    out += rule;
  };
  switch (relation.kind) {
    case Relation::Kind::kGreaterThan:
      add("> " + std::string(relation.other));
      break;
    case Relation::Kind::kLessThan:
      add("< " + std::string(relation.other));
      break;
    case Relation::Kind::kAtMost:
      add("<= " + std::string(relation.other));
      break;
    case Relation::Kind::kSumNotNegative:
      add(std::string(relation.other) + " + this >= 0");
      break;
    case Relation::Kind::kNone:
      break;
  }
  if (multiple_of_step) add("integer multiple of step_s");
  if (type == FieldType::kSchedule) add("times < duration_s");
  return out;
}

bool FieldSpec::InRange(double value) const {
  if (min && (min->inclusive ? value < min->value : value <= min->value)) return false;
  if (max && (max->inclusive ? value > max->value : value >= max->value)) return false;
  return true;
}

const std::vector<FieldSpec>& ScenarioFields() {
  static const std::vector<FieldSpec> fields = BuildFields();
  return fields;
}

const FieldSpec* FindField(std::string_view key) {
  for (const FieldSpec& f : ScenarioFields()) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

const std::vector<std::string_view>& ScenarioSections() {
  static const std::vector<std::string_view> sections = [] {
    std::vector<std::string_view> out;
    for (const FieldSpec& f : ScenarioFields()) {
      const std::string_view section = f.Section();
      if (section.empty()) continue;
      bool seen = false;
      for (std::string_view s : out) seen = seen || s == section;
      if (!seen) out.push_back(section);
    }
    return out;
  }();
  return sections;
}

std::string FormatDouble(double value) {
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  if (ec != std::errc()) std::abort();  // 64 chars always hold a shortest double
  std::string out(buf.data(), end);
  if (std::isinf(value)) out = value > 0 ? ".inf" : "-.inf";
  if (std::isnan(value)) out = ".nan";
  return out;
}

std::string FormatFieldValue(const FieldSpec& field, const Scenario& s) {
  return std::visit(
      [&s](const auto& access) -> std::string {
        using T = std::remove_cvref_t<decltype(access.get(s))>;
        const T& v = access.get(s);
        if constexpr (std::is_same_v<T, double>) {
          return std::isnan(v) ? std::string() : FormatDouble(v);
        } else if constexpr (std::is_same_v<T, int>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::string>) {
          return QuoteString(v);
        } else {
          std::string out = "[";
          for (std::size_t i = 0; i < v.points.size(); ++i) {
            if (i > 0) out += ", ";
            out += '[';
            out += FormatDouble(v.points[i][0]);
            out += ", ";
            out += FormatDouble(v.points[i][1]);
            out += ']';
          }
          out += ']';
          return out;
        }
      },
      field.access);
}

std::string DefaultText(const FieldSpec& field) {
  switch (field.requirement.kind) {
    case Requirement::Kind::kAlways:
      return "required";
    case Requirement::Kind::kWhen:
      return "required if " + std::string(field.requirement.selector) + "=" +
             std::string(field.requirement.value);
    case Requirement::Kind::kOptional:
      break;
  }
  const Scenario defaults;
  std::string text = FormatFieldValue(field, defaults);
  if (text.empty()) {
    text = field.unset_meaning.empty() ? std::string("unset")
                                       : "unset (= " + std::string(field.unset_meaning) + ")";
  }
  return text;
}

}  // namespace awdsim
