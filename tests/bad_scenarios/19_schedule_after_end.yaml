# expect: breakpoint 2: time 5 s is not before the end of the run, duration_s = 4 s
# line: 9
name: late
duration_s: 4
bench:
  slip_speed_rad_s: 1.0
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [5, 2.0e12]]
