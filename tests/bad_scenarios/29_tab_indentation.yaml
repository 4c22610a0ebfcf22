# expect: indented with a tab; YAML allows spaces only
# line: 5
name: tabs
coupling:
	elasticity_Pa_m3: 9.3e12
