#pragma once
/// @file
/// Metrics of a car run (kind vehicle), from its logged signals; definitions in README.md,
/// "Metrics". The launch starts at the first throttle breakpoint t0 (0 without a schedule).

#include <string>

#include "metrics/metric_catalog.h"
#include "sim/car_simulation.h"

namespace awdsim {

struct CarMetrics {
  double launch_time_s{0.0};  ///< t0: the first throttle breakpoint
  /// ∫T_rear dt / ∫(T_front + T_rear) dt over [t0, end]
  double rear_torque_share{NAN};
  /// mean rear axle torque over the last output.final_window_fraction of [t0, end]
  double rear_torque_final_Nm{NAN};
  /// from t0 until the rear axle torque first reaches 90 % of rear_torque_final_Nm
  /// (interpolated); NaN if it never does
  double rear_torque_build_up_time_s{NAN};
  double peak_front_slip_ratio{NAN};  ///< max over t >= t0 of |κ| of the two front wheels
  /// ∫|κ| dt over [t0, end], the mean of the two front wheels' integrals [s]
  double front_slip_integral_s{NAN};
  double speed_gain_1s_m_s{NAN};  ///< v(t0 + 1 s) − v(t0); NaN if the run is shorter
  double speed_gain_3s_m_s{NAN};  ///< v(t0 + 3 s) − v(t0)
  double pressure_final_Pa{NAN};
  double pressure_peak_Pa{NAN};
  double front_rear_speed_ratio_final{NAN};  ///< mean front / mean rear wheel speed at the end
  long needle_travel_steps{0};
  double clutch_energy_J{NAN};  ///< ∫ |T_c·ω| dt over the run, coupling torque and slip
  /// from the first brake-light or ABS rising edge until the valve is fully open or the
  /// coupling torque is at most 10 % of its value at the edge; NaN without brake or ABS
  double coupling_open_time_s{NAN};
};

CarMetrics ComputeCarMetrics(const CarSimulation& sim);

/// metrics.json text (deterministic).
std::string CarMetricsJson(const CarSimulation& sim, const CarMetrics& m, const MetricList& list);

/// The short summary the command line prints (wall time given by the caller).
std::string CarSummary(const CarSimulation& sim, const CarMetrics& m, double wall_s);

}  // namespace awdsim
