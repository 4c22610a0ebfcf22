name: bench_10rpm_pi
duration_s: 4
bench: {slip_speed_rad_s: 1.0471975511965976, slip_speed_step_rad_s: 0.5, slip_speed_step_time_s: 2}
controller:
  type: pi
  gain_s_m3: 2.5e6
  integral_time_s: 0.1
  tracking_time_s: 0.03
  pressure_setpoint_schedule: [[0, 3e6], [2, 5e6]]
solver: {relative_tolerance: 1e-8, max_steps_per_macro_step: 5000}
output: {decimation: 2, settle_band: 0.02}
#set controller.pressure_setpoint_schedule=[[0,1e6],[1,7e6]]
