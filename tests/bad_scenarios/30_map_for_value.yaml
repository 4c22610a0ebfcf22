# expect: key 'duration_s': expected a finite number (unit s) > 0, got a map
# line: 5
name: map_value
duration_s:
  value: 4
