# expect: key 'driveline.throttle_map': row 3: the last row must be [1, 1], got [1, 0.95]
# line: 12
name: vehicle_throttle_map
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
driveline:
  throttle_map: [[0, 0], [0.5, 0.6], [1, 0.95]]
