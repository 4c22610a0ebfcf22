#pragma once
/// @file
/// EditDistance: the Levenshtein distance (insertions, deletions and substitutions of one
/// character each count 1), for the "did you mean" suggestions of the scenario loader, the
/// sweep and suite readers and the metric catalogue. Each caller keeps its own rule for what is
/// near enough to suggest.

#include <cstddef>
#include <string_view>

namespace awdsim {

std::size_t EditDistance(std::string_view a, std::string_view b);

}  // namespace awdsim
