# expect: /data/corrupt.dbc:10: expected the sign '+' (unsigned) or '-' (signed) after the byte order
# line: 12
name: can_corrupt_dbc
kind: vehicle
duration_s: 1
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
controller:
  type: open_loop
  stiffness_schedule: [[0, 2.0e11]]
can:
  dbc_file: data/corrupt.dbc   # relative to this file's folder; its line 10 has a bad sign
