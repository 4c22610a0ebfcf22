# expect: got the quoted string "9.3e12"
# line: 11
name: quoted_number
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
coupling:
  elasticity_Pa_m3: "9.3e12"
