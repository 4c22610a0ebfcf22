#include "vehicle/road.h"

#include <array>
#include <cmath>
#include <string_view>
#include <utility>

#include "common/input_error.h"

namespace awdsim {
namespace {

// a location that knows only the key; the loader that knows the file and line rethrows
InputLocation KeyOnly(std::string key) { return InputLocation{"", 0, 0, std::move(key)}; }

struct NamedSurface {
  std::string_view name;
  double mu;
};

// PARAMETERS.md, "Road friction": handbook ranges (L–M)
constexpr std::array<NamedSurface, 5> kSurfaces{{
    {"tarmac", 1.0},
    {"wet", 0.7},
    {"gravel", 0.6},
    {"snow", 0.3},
    {"ice", 0.1},
}};

bool ValidMu(double mu) { return std::isfinite(mu) && mu > 0.0; }

}  // namespace

Road::Road(double default_mu, std::vector<FrictionPatch> patches)
    : default_mu_(default_mu), patches_(std::move(patches)) {
  if (!ValidMu(default_mu_)) {
    throw InputError(KeyOnly("road.mu"),
                     "friction must be finite and > 0, got " + std::to_string(default_mu_));
  }
  for (std::size_t i = 0; i < patches_.size(); ++i) {
    const FrictionPatch& p = patches_[i];
    const std::string key = "road.patches[" + std::to_string(i) + "]";
    if (!ValidMu(p.mu)) {
      throw InputError(KeyOnly(key + ".mu"),
                       "friction must be finite and > 0, got " + std::to_string(p.mu));
    }
    const bool finite = std::isfinite(p.x_min_m) && std::isfinite(p.x_max_m) &&
                        std::isfinite(p.y_min_m) && std::isfinite(p.y_max_m);
    if (!finite || p.x_min_m > p.x_max_m || p.y_min_m > p.y_max_m) {
      throw InputError(KeyOnly(key),
                       "expected a rectangle with finite x_min_m <= x_max_m and y_min_m <= "
                       "y_max_m");
    }
  }
}

double Road::MuAt(double x_m, double y_m) const {
  // last patch wins: search from the back
  for (auto it = patches_.rbegin(); it != patches_.rend(); ++it) {
    if (x_m >= it->x_min_m && x_m <= it->x_max_m && y_m >= it->y_min_m && y_m <= it->y_max_m) {
      return it->mu;
    }
  }
  return default_mu_;
}

double SurfaceMu(const std::string& name) {
  for (const NamedSurface& s : kSurfaces) {
    if (s.name == name) return s.mu;
  }
  std::string known;
  for (const NamedSurface& s : kSurfaces) {
    if (!known.empty()) known.append(", ");
    known.append(s.name);
  }
  throw InputError({}, "unknown surface '" + name + "', expected one of: " + known);
}

}  // namespace awdsim
