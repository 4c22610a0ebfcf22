# expect: key 'road.patches': row 2: x_min_m = 50 must be <= x_max_m = 10
# line: 13
name: vehicle_reversed_patch
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
road:
  patches: [[0, 10, -5, 5, 0.3],
            [50, 10, -5, 5, 0.3]]
