# expect: key 'controller.setpoint_source': expected one of schedule | torque_share, got 'torque'
# line: 9
name: unknown_setpoint_source
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: pi_scheduled
  setpoint_source: torque
