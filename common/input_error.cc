#include "common/input_error.h"

#include <cstdio>

namespace awdsim {
namespace {

std::string Format(const InputLocation& where, const std::string& problem) {
  // appends only: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string
  std::string out = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) {
    out.append(":").append(std::to_string(where.line));
    if (where.column > 0) out.append(":").append(std::to_string(where.column));
  }
  out.append(": ");
  if (!where.key.empty()) out.append("key '").append(where.key).append("': ");
  out.append(problem);
  return out;
}

}  // namespace

InputError::InputError(InputLocation where, const std::string& problem)
    : std::runtime_error(Format(where, problem)), where_(std::move(where)), problem_(problem) {}

void RefuseKey(const std::string& key, const std::string& problem) {
  InputLocation where;
  where.key = key;
  throw InputError(where, problem);
}

std::string NumberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace awdsim
