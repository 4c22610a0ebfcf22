# expect: expected a map of scenario keys at the top level, got 'bench_10rpm'
# line: 3
bench_10rpm
