#pragma once
/// @file
/// Name-keyed values in the order they were given: the map-valued scenario keys
/// (`controller.parameters: {name: number}`, `controller.fmu_map: {name: name}`). A vector of
/// pairs, not a std::map, so that file order is kept (dumps and plugin calls are deterministic
/// and read as written). Names are unique; the loader refuses duplicates.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace awdsim {

using NumberMap = std::vector<std::pair<std::string, double>>;
using NameMap = std::vector<std::pair<std::string, std::string>>;

/// The entry named `name`, or nullptr.
template <class Map>
const typename Map::value_type* FindNamed(const Map& map, std::string_view name) {
  for (const auto& entry : map)
    if (entry.first == name) return &entry;
  return nullptr;
}

}  // namespace awdsim
