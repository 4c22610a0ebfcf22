# expect: key 'coupling.elasticity_Pa_m3': value -9.3e+12 is out of range: expected a value > 0
# line: 11
name: negative_elasticity
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
coupling:
  elasticity_Pa_m3: -9.3e12
