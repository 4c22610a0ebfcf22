# expect: coupling.relief_pressure_Pa = 2e+05 must be > coupling.feed_pressure_Pa = 3e+05
# line: 11
name: relief_below_feed
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
coupling:
  relief_pressure_Pa: 2.0e5
