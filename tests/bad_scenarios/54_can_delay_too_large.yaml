# expect: key 'can.delay_samples': value 5 is out of range: expected an integer in [0, 4]
# line: 12
name: can_delay_too_large
kind: vehicle
duration_s: 1
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
can:
  delay_samples: 5   # the thesis: up to 4 samples
