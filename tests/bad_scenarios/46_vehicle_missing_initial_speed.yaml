# expect: key 'driver.initial_speed_m_s': required key is missing (needed because kind is 'vehicle')
# line: 4
name: vehicle_no_speed
kind: vehicle
duration_s: 4
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
driveline:
  gear: 2
