# expect: key 'driveline.gear_ratios': entry 2 = 0 is out of range: expected a value > 0
# line: 12
name: vehicle_zero_ratio
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
driveline:
  gear_ratios: [3.61, 0, 1.37]
