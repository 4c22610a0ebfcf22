# expect: key 'can.asc_log': only applies to kind: vehicle
# line: 11
name: bench_with_can
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
can:
  asc_log: true   # the bench has no bus
