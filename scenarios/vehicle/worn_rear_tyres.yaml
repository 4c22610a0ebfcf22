# Worn rear tyres or a spare wheel with a rolling radius 5 % smaller than the front ones: at
# equal road speed the rear of the coupling turns faster than the front, so the coupling cannot
# send torque rearwards (thesis ch. 4, "special problems": torque only flows from the faster to
# the slower shaft) — it would brake the rear axle instead. Full throttle on tarmac from 30 km/h
# in second gear with the valve at the table's maximum.
name: worn_rear_tyres
kind: vehicle
duration_s: 4
step_s: 0.001
driver:
  initial_speed_m_s: 8.333333333   # 30 km/h
  throttle_schedule:
    - [0.5, 1.0]
driveline:
  gear: 2
tyres:
  rear_radius_scale: 0.95   # more than the front tyres' driving slip (about 3 %)
road:
  surface: tarmac
coupling:
  pump_capacity_m3_rad: 0.7e-6   # the car's pump has half the bench pump's capacity (thesis 6.4.1)
  elasticity_Pa_m3: 9.3e12       # same hydraulics as on the bench
  initial_pressure_Pa: 3.0e5
controller:
  type: open_loop
  sample_time_s: 0.01
  stiffness_schedule:
    - [0, 8.0e12]
