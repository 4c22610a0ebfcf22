# expect: key 'bench.slip_speed_rad_s': value -1 is out of range: expected a value >= 0
# line: 6
name: neg
duration_s: 4
bench:
  slip_speed_rad_s: -1
controller:
  stiffness_schedule: [[0, 1e12]]
