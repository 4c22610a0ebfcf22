# expect: no signal 'WheelSpeed_FL': the bus needs the signals
# line: 12
name: can_dbc_without_wheel_speeds
kind: vehicle
duration_s: 1
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
can:
  dbc_file: data/no_wheel_speeds.dbc
