# The car's launch (thesis 6.4.2 procedure 1: full throttle from 30 km/h in 2nd gear at
# 0.5 s) over controller x road friction x design d x tyre slip stiffness:
# 2 x 6 x 6 x 3 = 216 cases of 4 s each (about 0.1 s of CPU time a case, bench/README.md).
#   awdsim sweep sweeps/car_controllers_mu_d.yaml --jobs 2
# The controllers that run today: open_loop (the base's stiffness command, open at cruise and
# the table's maximum at the throttle step, a stand-in for the car's `existing` control; d
# does not act on it, so its 6 d cases per mu and tyre repeat one run) and pi_scheduled (the
# thesis's gain-scheduled PI, designed from zeta and d, tracking a 15 bar set-point from the
# throttle step). The lead adds `existing` to the controller axis when it lands.
base: ../scenarios/vehicle/launch_gravel_2nd_30kmh.yaml
set:
  duration_s: 4                  # the launch and the 3 s speed gain after it
  controller.pressure_setpoint_schedule: [[0, 3.0e5], [0.5, 1.5e6]]
  controller.design_pump_capacity_m3_rad: 0.7e-6   # the car's pump (thesis 6.4.1)
  controller.design_elasticity_Pa_m3: 9.3e12
  controller.design_feed_pressure_Pa: 3.0e5
axes:
  - key: controller.type
    values: [open_loop, pi_scheduled]
  - key: road.mu
    range: {start: 0.3, stop: 0.8, count: 6}
  - key: controller.design_d
    range: {start: 1.0, stop: 2.5, count: 6}
  - key: tyres.slip_stiffness_scale
    values: [0.5, 0.6, 0.8]
