# Take-off (thesis 8.7.1): brakes set and about 80 % power, brakes released, ground roll,
# rotation and climb-out. The thesis's expectations: a high-pass surge spike at brake
# release, a positive pitch tilt while the acceleration lasts, no limit reached.
# Brno-Tuřany (LKTB), runway 27, elevation 237 m; the Evektor SportStar of the SimStar.
description: SportStar take-off from Brno-Tuřany runway 27
aircraft: ../aircraft/sportstar.yaml
washout: ../washout/classical.yaml
platform: ../platform/aeroworks-model.yaml
duration_s: 52
rate_hz: 40
initial:
  lat_deg: 49.1513
  lon_deg: 16.6944
  alt_m: 237
  euler_deg: [0, 0, 276]
  velocity_ned_mps: [0, 0, 0]
  trim: ground
  controls: {throttle: 0.8, brakes: 1}
events:
  - {t_s: 5, event: release_brakes}
inputs:
  - {t_s: 5, control: throttle, ramp: 1.0, duration_s: 2}
  - {t_s: 17, control: elevator, ramp: -0.6, duration_s: 2}
  - {t_s: 21, control: elevator, ramp: -0.08, duration_s: 2}
expect:
  - {column: out_of_range, max: 0}     # the thesis: no limit reached
  - {column: frozen, max: 0}
