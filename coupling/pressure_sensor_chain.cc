#include "coupling/pressure_sensor_chain.h"

#include <algorithm>
#include <cmath>

namespace awdsim {

PressureSensorChain::PressureSensorChain(const CouplingParams& p)
    : sensor_gain_V_Pa_(p.sensor_output_max_V / p.sensor_range_Pa),
      sensor_output_max_V_(p.sensor_output_max_V),
      ad_input_gain_(p.amplifier_gain / p.divider_ratio),
      codes_per_V_(std::ldexp(1.0, p.adc_bits) / p.adc_reference_V),
      max_code_(std::ldexp(1.0, p.adc_bits) - 1.0),
      lsb_Pa_(p.adc_reference_V / std::ldexp(1.0, p.adc_bits) * p.divider_ratio / p.amplifier_gain *
              p.sensor_range_Pa / p.sensor_output_max_V),
      measurable_max_Pa_(std::min(p.sensor_range_Pa, std::ldexp(1.0, p.adc_bits) * lsb_Pa_)),
      quantisation_on_(p.AdcQuantOn()),
      filter_on_(p.FilterOn()),
      filter_gain_(-std::expm1(-p.adc_period_s / p.filter_time_constant_s)) {}

double PressureSensorChain::Convert(double pressure_Pa) {
  // sensor output saturates at 0 and V_max (fmax/fmin also map NaN to 0)
  const double sensor_V =
      std::fmin(std::fmax(pressure_Pa * sensor_gain_V_Pa_, 0.0), sensor_output_max_V_);
  // amplifier and divider to the A/D input, then the A/D's code
  const double ad_V = sensor_V * ad_input_gain_;
  const double code = std::fmin(std::floor(ad_V * codes_per_V_), max_code_);
  last_code_ = static_cast<int>(code);
  // calibration: mid-tread value of the code, or the exact inverse of the linear chain
  if (quantisation_on_) return (code + 0.5) * lsb_Pa_;
  return std::fmin(std::fmax(pressure_Pa, 0.0), measurable_max_Pa_);
}

void PressureSensorChain::Reset(double pressure_Pa) { measured_Pa_ = Convert(pressure_Pa); }

double PressureSensorChain::Sample(double pressure_Pa) {
  const double reading_Pa = Convert(pressure_Pa);
  // first-order low-pass discretised exactly for a held input
  measured_Pa_ =
      filter_on_ ? measured_Pa_ + filter_gain_ * (reading_Pa - measured_Pa_) : reading_Pa;
  return measured_Pa_;
}

}  // namespace awdsim
