# expect: the scenario file is empty
# line: 1
# name: commented_out
# duration_s: 4
