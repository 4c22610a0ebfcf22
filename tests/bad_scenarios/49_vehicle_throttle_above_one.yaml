# expect: key 'driver.throttle_schedule': breakpoint 1: value 1.2 is out of range: expected a value in [0, 1]
# line: 9
name: vehicle_throttle_120
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
  throttle_schedule:
    - [0.5, 1.2]   # 120 %
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
