#pragma once
/// @file
/// PressureSensorChain: the ECU's pressure reading (thesis ch. 6.1, appendix C/D): sensor
/// 0–10 MPa → 0–5 V, non-inverting amplifier ×5, the A/D's 5:1 input divider, a 10-bit A/D
/// sampled every 2 ms, calibration back to Pa, and a digital low-pass H(s) = 1/(T_f·s + 1):
///
///   V_s  = clamp(p/p_range·V_max, 0, V_max),  V_ad = V_s·G_amp/r_div
///   code = clamp(floor(V_ad/V_ref·2^bits), 0, 2^bits − 1)               (quantised)
///   x    = (code + 1/2)·LSB,  LSB = V_ref/2^bits · r_div/G_amp · p_range/V_max
///   y_k  = y_{k−1} + (1 − exp(−h/T_f))·(x_k − y_{k−1})                 (exact ZOH, h =
///   adc_period_s)
///
/// The calibration is the exact inverse of the linear chain; a quantised code is read at the
/// middle of its interval (mid-tread), so inside the measurable range |x − p| <= LSB/2.
/// Without quantisation the chain is linear and its calibration the exact inverse, so x is the
/// pressure clamped to the measurable range [0, min(p_range, 2^bits·LSB)], computed without the
/// round trip through volts (no round-off: the ideal chain returns p exactly). Without the
/// filter y = x. A NaN pressure reads as 0 (the sensor clamps; the master counts NaN states).
/// Reads:  true clutch pressure p [Pa], once per adc_period_s.
/// Writes: filtered measured pressure y [Pa], the last A/D code [-].

#include "coupling/coupling_params.h"

namespace awdsim {

class PressureSensorChain {
 public:
  /// Copies the chain's gains, A/D resolution and filter; the filter starts at 0 Pa.
  explicit PressureSensorChain(const CouplingParams& p);

  /// Filter state set to the calibrated reading of pressure p [Pa] (one conversion).
  void Reset(double pressure_Pa);

  /// One A/D conversion of pressure p [Pa] (call every adc_period_s); returns the new
  /// filtered value y [Pa].
  double Sample(double pressure_Pa);

  /// The filtered measured pressure y [Pa] after the last Sample/Reset.
  double Measured_Pa() const { return measured_Pa_; }

  /// The last A/D code ∈ [0, 2^bits − 1] (without quantisation: the code a quantising A/D
  /// would have given).
  int LastCode() const { return last_code_; }

  /// One A/D step in pressure [Pa]: V_ref/2^bits · r_div/G_amp · p_range/V_max.
  double Lsb_Pa() const { return lsb_Pa_; }

 private:
  // one conversion: sets last_code_, returns the calibrated (unfiltered) reading x [Pa]
  double Convert(double pressure_Pa);

  double sensor_gain_V_Pa_;     // V_max/p_range
  double sensor_output_max_V_;  // V_max
  double ad_input_gain_;        // G_amp/r_div: sensor volts to A/D volts
  double codes_per_V_;          // 2^bits/V_ref
  double max_code_;             // 2^bits − 1
  double lsb_Pa_;               // one code in Pa
  double measurable_max_Pa_;    // min(p_range, 2^bits·LSB)
  bool quantisation_on_;        // AdcQuantOn()
  bool filter_on_;              // FilterOn()
  double filter_gain_;          // 1 − exp(−h/T_f)
  double measured_Pa_{0.0};     // y
  int last_code_{0};
};

}  // namespace awdsim
