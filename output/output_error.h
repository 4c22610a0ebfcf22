#pragma once
/// @file
/// OutputError: writing a run's results failed (cannot create the output directory, disk
/// full, a path that is a file, a stream that refuses the bytes). Distinct from InputError
/// (bad user input, exit code 2) and SimulationError (the run itself failed): the run may
/// have been fine, its results could not be stored. what() names the path and the system's
/// own message (strerror).

#include <stdexcept>

namespace awdsim {

/// Results could not be written; what() is "<what failed> '<path>': <strerror>".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace awdsim
