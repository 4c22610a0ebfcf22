# expect: key 'road.surface': expected one of tarmac | gravel | wet | snow | ice, got 'asphalt'
# line: 12
name: vehicle_asphalt
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
road:
  surface: asphalt
