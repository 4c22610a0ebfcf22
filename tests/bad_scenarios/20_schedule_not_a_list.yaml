# expect: key 'controller.stiffness_schedule': expected a list of [time_s, value] pairs, got '1e12'
# line: 9
name: scalar_schedule
duration_s: 4
bench:
  slip_speed_rad_s: 1.0
controller:
  type: open_loop
  stiffness_schedule: 1e12
