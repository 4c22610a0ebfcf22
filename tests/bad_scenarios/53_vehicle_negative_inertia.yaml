# expect: key 'vehicle.yaw_inertia_kg_m2': value -2830 is out of range
# line: 12
name: vehicle_negative_inertia
kind: vehicle
duration_s: 4
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
vehicle:
  yaw_inertia_kg_m2: -2830   # a sign slip: inertias are > 0
