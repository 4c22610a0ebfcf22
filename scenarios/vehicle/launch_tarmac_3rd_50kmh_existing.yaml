# Thesis ch. 6.4.2 procedure 3: full-throttle acceleration from 50 km/h in third gear on a paved road.
# The car starts rolling straight at 50 km/h in gear 3 in steady state (cruise throttle),
# and the driver floors the accelerator at 0.5 s.
# The valve follows the `existing` controller, a model of today's control (thesis ch. 1.2,
# controllers/existing_controller.h): open loop on the table, the stiffness that gives 45 % of
# the driving torque at the differential speed it supposes from the vehicle speed; its slip,
# brake and safe modes.
name: launch_tarmac_3rd_50kmh_existing
kind: vehicle
duration_s: 6
step_s: 0.001
driver:
  initial_speed_m_s: 13.88888889   # 50 km/h
  throttle_schedule:
    - [0.5, 1.0]
driveline:
  gear: 3
road:
  surface: tarmac
coupling:
  pump_capacity_m3_rad: 0.7e-6   # the car's pump has half the bench pump's capacity (thesis 6.4.1)
  elasticity_Pa_m3: 9.3e12       # same hydraulics as on the bench
  initial_pressure_Pa: 3.0e5
controller:
  type: existing
  sample_time_s: 0.01
  # the ECU designer's constants (not the coupling's): the car's pump has half the bench's
  # capacity (thesis 6.4.1); p_f as on the bench
  design_pump_capacity_m3_rad: 0.7e-6
  design_feed_pressure_Pa: 3.0e5
  rear_torque_share: 0.45              # the same wanted share as the pressure control's
  existing_supposed_slip_rad_m: 0.13   # supposed omega = 0.13 rad/m * v: 2 % tyre-slip difference
