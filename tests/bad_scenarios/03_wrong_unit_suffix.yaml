# expect: did you mean 'coupling.feed_pressure_Pa'?
# line: 11
name: wrong_unit_suffix
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
coupling:
  feed_pressure_bar: 3
