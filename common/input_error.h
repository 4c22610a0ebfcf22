#pragma once
/// @file
/// InputError: the one exception type for bad user input (scenario files, --set, CLI values).
/// It carries where the problem is (file, 1-based line and column, dotted key path) and what
/// was expected, so the command line can print one precise line and exit with code 2.

#include <stdexcept>
#include <string>

namespace awdsim {

/// Where in the user's input something was found. line/column are 1-based; 0 means unknown.
struct InputLocation {
  std::string file;  ///< file path as given by the user, or "--set" for overrides
  int line{0};       ///< 1-based line, 0 if unknown
  int column{0};     ///< 1-based column, 0 if unknown
  std::string key;   ///< dotted key path, e.g. "coupling.elasticity_Pa_m3"; may be empty
};

/// Bad user input. what() is the full one-line message "file:line:col: key: problem".
class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, const std::string& problem);

  const InputLocation& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  InputLocation where_;
  std::string problem_;
};

/// Throws InputError for `key` with no place: for checks that run after the input was read (a
/// controller's parameters), whose caller puts the place in (sim/coupling_ecu.cc).
[[noreturn]] void RefuseKey(const std::string& key, const std::string& problem);

/// `v` with all 17 significant digits ("%.17g"), for messages that quote a value exactly.
std::string NumberText(double v);

/// A failure of the simulation itself (solver failure, NaN state): exit code 1.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace awdsim
