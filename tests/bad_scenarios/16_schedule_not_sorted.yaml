# expect: breakpoint 3: time 0.5 s is not after the previous breakpoint's 2 s
# line: 12
name: unsorted
duration_s: 4
bench:
  slip_speed_rad_s: 1.0
controller:
  type: open_loop
  stiffness_schedule:
    - [0, 1.0e12]
    - [2, 2.0e12]
    - [0.5, 3.0e12]
