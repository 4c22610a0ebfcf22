#pragma once
/// @file
/// The baseline of a regression suite: every case's metrics as last reviewed. A JSON file,
/// deterministic and sorted so that a change to it reads well in a diff:
///
///     {
///       "format": "awdsim-regression-baseline-1",
///       "suite": "awdsim_regression",
///       "awdsim_version": "0.1.0",
///       "cases": {
///         "open_loop_10rpm": {
///           "clutch_energy_J": 1234.5678,
///           "needle_travel_steps": 147,
///           "step0_rise_time_s": null,          <- NaN: undefined (JSON has no NaN)
///           ...
///         },
///         ...
///       }
///     }
///
/// Cases and their metrics are sorted by name (byte order); numbers are written in the
/// shortest form that reads back as the identical double (output/json_writer.h) and read back
/// with std::from_chars, so a baseline round-trips bit for bit.

#include <map>
#include <string>

namespace awdsim {

struct Baseline {
  std::string suite;
  std::string awdsim_version;
  /// case name → metric name → value (NaN for null)
  std::map<std::string, std::map<std::string, double>> cases;
};

/// The baseline as JSON text (sorted, deterministic, a newline at the end).
std::string BaselineJson(const Baseline& b);

/// Reads a baseline file; throws InputError naming the file (and line) if it cannot be read or
/// is not a baseline.
Baseline LoadBaselineFile(const std::string& path);

/// As LoadBaselineFile from text; `file_label` names it in messages.
Baseline LoadBaselineString(const std::string& json, const std::string& file_label);

/// Writes the baseline to `path` atomically (a temporary in the same folder, fsynced, renamed
/// over the old file); throws OutputError.
void WriteBaselineFile(const std::string& path, const Baseline& b);

}  // namespace awdsim
