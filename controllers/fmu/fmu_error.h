#pragma once
/// @file
/// How the FMU importer refuses a bad FMU or a bad wiring of one: an InputError at the
/// scenario key that selects it (`controller.fmu`, `controller.fmu_map.<variable>`,
/// `controller.parameters.<variable>`). The file is the .fmu (for the wiring keys: the FMU they
/// were checked against), or `<fmu>:modelDescription.xml` with line and column.

#include <string>

#include "common/input_error.h"

namespace awdsim::fmu {

/// The scenario key naming the FMU file.
inline constexpr const char* kFmuKey = "controller.fmu";

[[noreturn]] inline void Refuse(const std::string& file, const std::string& key,
                                const std::string& problem, int line = 0, int column = 0) {
  InputLocation where;
  where.file = file;
  where.line = line;
  where.column = column;
  where.key = key;
  throw InputError(where, problem);
}

}  // namespace awdsim::fmu
