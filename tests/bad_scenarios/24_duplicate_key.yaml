# expect: key 'coupling.elasticity_Pa_m3': duplicate key (first given at line 11)
# line: 12
name: duplicate_key
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
coupling:
  elasticity_Pa_m3: 9.3e12
  elasticity_Pa_m3: 9.0e12
