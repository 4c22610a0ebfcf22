# expect: controller.existing_cutoff_degC = 85 must be > controller.existing_derate_start_degC = 90
# line: 9
name: existing_cutoff_below_derate
duration_s: 4
bench:
  slip_speed_rad_s: 1.0472
controller:
  type: existing
  existing_cutoff_degC: 85
  ecu_torque_ratio: 2.781
