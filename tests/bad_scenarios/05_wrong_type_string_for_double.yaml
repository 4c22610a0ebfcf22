# expect: key 'duration_s': expected a finite number (unit s) > 0, got 'four'
# line: 4
name: wrong_type
duration_s: four
bench:
  slip_speed_rad_s: 1.0
controller:
  stiffness_schedule: [[0, 1e12]]
