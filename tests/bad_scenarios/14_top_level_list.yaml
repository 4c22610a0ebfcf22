# expect: expected a map of scenario keys at the top level, got a sequence
# line: 3
- name: list
- duration_s: 4
