# expect: got '1e999', which is outside the range of a double
# line: 11
name: number_too_large
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
coupling:
  elasticity_Pa_m3: 1e999
