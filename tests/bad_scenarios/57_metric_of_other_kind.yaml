# expect: key 'output.metrics': metric 'speed_gain_1s_m_s' does not apply to kind: bench
# line: 11
name: metric_of_other_kind
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
output:
  metrics: [rise_time_s, speed_gain_1s_m_s]   # a car launch metric on the bench
