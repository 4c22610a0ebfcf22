# expect: key 'controller.gain_s_m3': required key is missing (needed because controller.type is 'pi')
# line: 8
name: pi_no_gain
duration_s: 4
bench:
  slip_speed_rad_s: 1.0
controller:
  type: pi
  integral_time_s: 0.1
  pressure_setpoint_schedule: [[0, 3.0e6]]
