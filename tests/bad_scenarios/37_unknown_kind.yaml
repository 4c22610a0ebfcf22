# expect: key 'kind': expected one of bench | vehicle, got 'car'
# line: 10
name: unknown_kind
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
kind: car
