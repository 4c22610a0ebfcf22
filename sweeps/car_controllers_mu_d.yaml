# The car's launch (thesis 6.4.2 procedure 1: full throttle from 30 km/h in 2nd gear at
# 0.5 s) over controller x road friction x design d x tyre slip stiffness:
# 2 x 6 x 6 x 3 = 216 cases of 4 s each (about 0.1 s of CPU time a case, bench/README.md).
#   awdsim sweep sweeps/car_controllers_mu_d.yaml --jobs 2
# The two controllers the thesis compares in the car (ch. 6.4, 7.2): `existing` (today's
# control of ch. 1.2; d does not act on it, so its 6 d cases per mu and tyre repeat one run)
# and `pi_scheduled` (the gain-scheduled PI designed from zeta and d, tracking the torque-share
# set-point, 45 % of the driving torque to the rear, with hand-over to `existing` when braking
# or at large front slip). Both read their parameters from the base scenario.
base: ../scenarios/vehicle/launch_gravel_2nd_30kmh_pi_scheduled.yaml
set:
  duration_s: 4                  # the launch and the 3 s speed gain after it
axes:
  - key: controller.type
    values: [existing, pi_scheduled]
  - key: road.mu
    range: {start: 0.3, stop: 0.8, count: 6}
  - key: controller.design_d
    range: {start: 1.0, stop: 2.5, count: 6}
  - key: tyres.slip_stiffness_scale
    values: [0.5, 0.6, 0.8]
