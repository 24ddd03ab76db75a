# Take-off (thesis 8.7.1): brakes set and about 80 % power, take-off flaps (15 deg),
# brakes released, ground roll, rotation and climb-out. The thesis's expectations: a high-pass surge spike at brake
# release, a positive pitch tilt while the acceleration lasts, no limit reached.
# Brno-Tuřany (LKTB), runway 27, elevation 237 m; the Evektor SportStar of the SimStar.
description: SportStar take-off from Brno-Tuřany runway 27
aircraft: ../aircraft/sportstar.yaml
washout: ../washout/classical.yaml
platform: ../platform/aeroworks-model.yaml
duration_s: 45
rate_hz: 40
initial:
  lat_deg: 49.1513
  lon_deg: 16.6944
  alt_m: 237
  euler_deg: [0, 0, 276]
  velocity_ned_mps: [0, 0, 0]
  trim: ground
  controls: {throttle: 0.8, brakes: 1, flaps_deg: 15}
events:
  - {t_s: 5, event: release_brakes}
inputs:
  - {t_s: 5, control: throttle, ramp: 1.0, duration_s: 2}
  # Rotate at about 48 KIAS (24.5 m/s), the SportStar's 45-50 KIAS: back stick lifts the
  # nose wheel against the weight it carries ahead of the mains.
  - {t_s: 20.5, control: elevator, ramp: -0.55, duration_s: 1.5}
  # As the nose comes up (about 10 deg), relax towards the climb's trim before lift-off;
  # hold the propeller's torque and slipstream with aileron and rudder once airborne.
  - {t_s: 22.2, control: elevator, ramp: -0.25, duration_s: 1.5}
  - {t_s: 22.5, control: aileron, ramp: -0.115, duration_s: 1.5}
  - {t_s: 22.5, control: rudder, ramp: -0.015, duration_s: 1.5}
  # Climb at about Vx-Vy (55-65 KIAS) with take-off flaps: the trim elevator at 30 m/s.
  - {t_s: 25.5, control: elevator, ramp: -0.2, duration_s: 4}
expect:
  - {column: out_of_range, max: 0}     # the thesis: no limit reached
  - {column: frozen, max: 0}
