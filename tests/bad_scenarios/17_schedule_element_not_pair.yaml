# expect: breakpoint 2: expected a [time_s, value] pair, got a sequence of 3
# line: 9
name: notpair
duration_s: 4
bench:
  slip_speed_rad_s: 1.0
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 2.0e12, 3.0e12]]
