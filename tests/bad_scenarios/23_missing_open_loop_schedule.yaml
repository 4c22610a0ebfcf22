# expect: key 'controller.stiffness_schedule': required key is missing (needed because controller.type is 'open_loop')
# line: 8
name: no_schedule
duration_s: 4
bench:
  slip_speed_rad_s: 1.0
controller:
  type: open_loop
