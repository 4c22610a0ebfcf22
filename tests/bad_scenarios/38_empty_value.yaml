# expect: key 'step_s': expected a finite number (unit s) > 0, got an empty value
# line: 10
name: empty_value
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
step_s:
