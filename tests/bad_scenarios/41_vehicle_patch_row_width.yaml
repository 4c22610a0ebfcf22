# expect: key 'road.patches': row 1: expected 5 numbers [x_min_m, x_max_m, y_min_m, y_max_m, mu], got a sequence of 4
# line: 13
name: vehicle_short_patch
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
road:
  patches:
    - [0, 50, -5, 5]   # the friction is missing
