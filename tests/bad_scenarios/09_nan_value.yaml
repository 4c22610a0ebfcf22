# expect: got '.nan' (NaN and infinities are not accepted)
# line: 11
name: nan_value
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
coupling:
  pump_capacity_m3_rad: .nan
