# Thesis ch. 6.4.2 procedure 1: full-throttle acceleration from 30 km/h in second gear on a dirt road (appendix C-1/C-2).
# The car starts rolling straight at 30 km/h in gear 2 in steady state (cruise throttle),
# and the driver floors the accelerator at 0.5 s. The coupling's valve follows an open-loop
# stiffness command, a stand-in for the car's existing control (the `existing` controller
# comes with the controllers issue): open at cruise, then the table's maximum at launch.
name: launch_gravel_2nd_30kmh
kind: vehicle
duration_s: 6
step_s: 0.001
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
  throttle_schedule:
    - [0.5, 1.0]
driveline:
  gear: 2
road:
  surface: gravel
tyres:
  slip_stiffness_scale: 0.6   # loose surface: lower slip stiffness (PARAMETERS.md, LKX 0.5-0.7)
coupling:
  pump_capacity_m3_rad: 0.7e-6   # the car's pump has half the bench pump's capacity (thesis 6.4.1)
  elasticity_Pa_m3: 9.3e12       # same hydraulics as on the bench
  initial_pressure_Pa: 3.0e5
controller:
  type: open_loop
  sample_time_s: 0.01
  stiffness_schedule:
    - [0, 2.0e11]     # valve open while cruising
    - [0.5, 8.0e12]   # the table's maximum at the throttle step
