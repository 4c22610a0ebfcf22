# expect: the scenario file is empty
# line: 1


