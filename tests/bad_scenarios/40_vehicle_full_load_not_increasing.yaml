# expect: row 3: speed_rad_s 157.1 is not above the previous row's 188.5; speed_rad_s must be strictly increasing
# line: 15
name: vehicle_unsorted_engine
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
driveline:
  full_load_torque_Nm:
    - [104.7, 160]
    - [188.5, 270]
    - [157.1, 230]
