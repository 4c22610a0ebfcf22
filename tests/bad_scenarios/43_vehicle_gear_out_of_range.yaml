# expect: key 'driveline.gear': driveline.gear = 5 does not exist: driveline.gear_ratios = [3.61, 2.06, 1.37, 0.98] has gears 1 to 4
# line: 12
name: vehicle_fifth_gear
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
driveline:
  gear: 5
