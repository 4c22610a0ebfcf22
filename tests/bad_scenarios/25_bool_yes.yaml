# expect: key 'coupling.ideal': expected true or false, got 'yes'
# line: 11
name: bool_yes
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: open_loop
  stiffness_schedule: [[0, 1.0e12], [1, 3.0e12]]
coupling:
  ideal: yes
