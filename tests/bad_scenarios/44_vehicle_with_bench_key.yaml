# expect: key 'bench.slip_speed_rad_s': only applies to kind: bench; this scenario is kind: vehicle
# line: 12
name: vehicle_bench_key
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
bench:
  slip_speed_rad_s: 1.0472
