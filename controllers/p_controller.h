#pragma once
/// @file
/// PController: proportional pressure controller (thesis ch. 8, the second one tried):
///
///   e(k) = r(k) − y(k),   v(k) = δ0 + K·e(k),   u(k) = clamp(v(k), δ_min, δ_max)
///
/// with δ0 = p_bias_Pa_s_m3 and K = gain_s_m3. On the linearised plant β/(s + α) it leaves the
/// stationary error e_ss = Δr·α/(α + Kβ) = Δr/(1 + K·k·ω) for a set-point change Δr away from
/// the operating point δ0 was chosen for. Memoryless: Reset has nothing to do.
/// Reads: time, pressure_measured_Pa. Writes: δ_cmd = u, the set-point r.

#include "controllers/controller.h"

namespace awdsim {

class PController final : public Controller {
 public:
  explicit PController(const ControllerParams& params) : params_(params) {}
  void Reset() override {}
  ValveCommand Step(const EcuInputs& in) override;

 private:
  ControllerParams params_;
};

}  // namespace awdsim
