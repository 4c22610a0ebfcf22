# A small bench sweep: the PI controller's gain K and integral time Ti around the thesis's
# design at 10 rpm (scenarios/bench/pi_10rpm.yaml: K = 9.89e5 s/m^3, Ti = 0.163 s), 3 x 4 = 12
# cases of the 30-50-70-30 bar set-point steps. Each case takes about 20 ms.
#   awdsim sweep sweeps/bench_pi_gains.yaml --jobs 2
base: ../scenarios/bench/pi_10rpm.yaml
axes:
  - key: controller.gain_s_m3
    values: [5.0e5, 9.89e5, 2.0e6]
  - key: controller.integral_time_s
    range: {start: 0.08, stop: 0.32, count: 4}
