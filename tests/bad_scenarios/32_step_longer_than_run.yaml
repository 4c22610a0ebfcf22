# expect: step_s = 5 must be <= duration_s = 4
# line: 10
name: step_longer_than_run
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
step_s: 5
