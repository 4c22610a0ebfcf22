# expect: did you mean 'bench.slip_speed_rad_s'?
# line: 10
name: key_in_wrong_section
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
slip_speed_rad_s: 1.0
