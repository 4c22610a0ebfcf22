# expect: key 'output.metrics': entry 2: unknown name 'rise_time'; did you mean 'rise_time_s'?
# line: 11
name: unknown_metric
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
output:
  metrics: [iae_Pa_s, rise_time]   # the unit suffix is part of the name
