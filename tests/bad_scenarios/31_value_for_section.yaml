# expect: key 'coupling': expected a map of 'coupling' keys
# line: 10
name: value_for_section
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
coupling: 9.3e12
