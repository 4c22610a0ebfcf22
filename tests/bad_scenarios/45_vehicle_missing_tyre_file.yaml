# expect: (given as 'data/no_such_tyre.tir'): no such file
# line: 12
name: vehicle_no_tyre_file
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
tyres:
  file: data/no_such_tyre.tir   # relative to this file's folder
