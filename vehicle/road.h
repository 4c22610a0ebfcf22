#pragma once
/// @file
/// Road: a flat ground z = 0 with friction patches. The friction coefficient μ at a point is
/// that of the last patch (axis-aligned rectangle, edges included) containing it, else the
/// default. Split friction (left/right) is two patches. μ here is relative to the tyre file's
/// test surface (the tyre's LMUX/LMUY scaling, tyres/tyre_model.h `mu_road`).
/// Reads: a world position (x, y) [m]. Writes: μ [-]. Stateless after construction.

#include <string>
#include <vector>

namespace awdsim {

/// One rectangle of constant friction, world frame.
struct FrictionPatch {
  double x_min_m{0.0};  ///< lower x edge, <= x_max_m
  double x_max_m{0.0};  ///< upper x edge
  double y_min_m{0.0};  ///< lower y edge, <= y_max_m
  double y_max_m{0.0};  ///< upper y edge
  double mu{1.0};       ///< friction relative to the tyre's test surface, > 0
};

class Road {
 public:
  /// Throws InputError (key "road.mu" or "road.patches[i]") for μ <= 0, NaN or an inverted
  /// rectangle.
  explicit Road(double default_mu = 1.0, std::vector<FrictionPatch> patches = {});

  /// μ at (x, y): the last patch containing the point wins, else the default. No allocation.
  double MuAt(double x_m, double y_m) const;

  double default_mu() const { return default_mu_; }
  const std::vector<FrictionPatch>& patches() const { return patches_; }

 private:
  double default_mu_;
  std::vector<FrictionPatch> patches_;
};

/// Friction of a named surface (PARAMETERS.md handbook ranges): tarmac 1.0, wet 0.7,
/// gravel 0.6, snow 0.3, ice 0.1. Throws InputError (problem names the known surfaces) for any
/// other name; the caller rethrows with the file/line/key it knows.
double SurfaceMu(const std::string& name);

}  // namespace awdsim
