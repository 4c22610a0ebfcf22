# expect: breakpoint 1: time -0.5 s is negative
# line: 9
name: negtime
duration_s: 4
bench:
  slip_speed_rad_s: 1.0
controller:
  type: open_loop
  stiffness_schedule: [[-0.5, 1.0e12]]
