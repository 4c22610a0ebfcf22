# expect: can.period_s = 0.0125 s must be an integer multiple (>= 1) of step_s = 0.001 s
# line: 13
name: can_period_not_multiple
kind: vehicle
duration_s: 1
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
can:
  enabled: true
  period_s: 0.0125
