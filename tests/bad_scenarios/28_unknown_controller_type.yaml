# expect: key 'controller.type': expected one of open_loop | pi | three_point | p | pi_scheduled
# line: 8
name: pid
duration_s: 4
bench:
  slip_speed_rad_s: 1.0
controller:
  type: pid
  stiffness_schedule: [[0, 1e12]]
