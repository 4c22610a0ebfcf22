name: bench_10rpm_open_loop
kind: bench
duration_s: 4
step_s: 0.001
bench:
  slip_speed_rad_s: 1.0471975511965976
coupling:
  ideal: true
  elasticity_Pa_m3: 9.3e12
  adc_bits: 10
controller:
  type: open_loop
  sample_time_s: 0.01
  stiffness_schedule:
    - [0, 1.0e12]
    - [1, 3.0e12]
