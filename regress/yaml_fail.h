#pragma once
/// @file
/// The refusal shared by the regression files' readers (suite, baseline, compared runs): an
/// InputError at a YAML node's place (file, 1-based line and column when the node has a mark)
/// and key. Internal to awdsim_regress.

#include <yaml-cpp/yaml.h>

#include <string>

#include "common/input_error.h"

namespace awdsim::regress_detail {

[[noreturn]] inline void Fail(const std::string& file, const YAML::Mark& mark,
                              const std::string& key, const std::string& problem) {
  InputLocation where;
  where.file = file;
  if (!mark.is_null()) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  where.key = key;
  throw InputError(where, problem);
}

}  // namespace awdsim::regress_detail
