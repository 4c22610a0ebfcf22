# expect: key 'coupling.adc_bits': expected an integer in [1, 24], got '10.5'
# line: 11
name: int_given_float
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
coupling:
  adc_bits: 10.5
