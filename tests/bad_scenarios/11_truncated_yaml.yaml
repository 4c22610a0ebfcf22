# expect: YAML syntax error
# line: 10
name: truncated
duration_s: 4
bench:
  slip_speed_rad_s: 1.0
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1,
