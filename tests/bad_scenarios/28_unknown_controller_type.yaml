# expect: key 'controller.type': expected one of open_loop | pi, got 'pid'
# line: 8
name: pid
duration_s: 4
bench:
  slip_speed_rad_s: 1.0
controller:
  type: pid
  stiffness_schedule: [[0, 1e12]]
