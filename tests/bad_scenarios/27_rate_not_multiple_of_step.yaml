# expect: coupling.adc_period_s = 0.0025 s must be an integer multiple (>= 1) of step_s = 0.001 s
# line: 11
name: rate_not_multiple_of_step
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
coupling:
  adc_period_s: 0.0025
