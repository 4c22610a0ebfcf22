# expect: key 'driveline.gear_ratios': expected a non-empty list of numbers, each > 0, got an empty list
# line: 12
name: vehicle_no_gears
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
driveline:
  gear_ratios: []
