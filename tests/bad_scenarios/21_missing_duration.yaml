# expect: key 'duration_s': required key is missing
# line: 3
name: no_duration
bench:
  slip_speed_rad_s: 1.0
controller:
  stiffness_schedule: [[0, 1e12]]
