# expect: key 'driveline.gear': only applies to kind: vehicle; this scenario is kind: bench, the default
# line: 11
name: bench_with_gear
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
driveline:
  gear: 3
