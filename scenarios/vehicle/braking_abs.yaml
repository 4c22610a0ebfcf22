# Braking from 70 km/h on tarmac: the coupling must let go so that ABS keeps control of each
# wheel (thesis ch. 1.2, 4). The valve is commanded open the moment the brakes come on (as the
# existing control's brake mode does); the coupling's torque must fall to zero while the car
# decelerates. Throttle closed at 0.5 s, brakes at 1.0 s (about 0.5 g, brake balance 70/30).
name: braking_abs
kind: vehicle
duration_s: 4
step_s: 0.001
driver:
  initial_speed_m_s: 19.44444444   # 70 km/h
  throttle_schedule:
    - [0.5, 0.0]
  brake_torque_schedule:
    - [0, 0.0]
    - [1.0, 900.0]   # per front wheel; the rear gets driver.rear_brake_ratio of it
  abs_schedule:       # ABS takes control of the wheels shortly after the brakes come on
    - [0, 0]
    - [1.2, 1]
driveline:
  gear: 3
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
    - [0, 4.0e12]
    - [1.0, 2.0e11]   # brake mode: valve fully open
