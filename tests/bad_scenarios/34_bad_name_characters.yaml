# expect: key 'name': expected a string matching [A-Za-z0-9_.-]+, got 'my bench run'
# line: 3
name: my bench run
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
