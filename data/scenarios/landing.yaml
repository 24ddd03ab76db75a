# Landing (thesis 8.7.3): a stabilised approach, the flare, touchdown on the main wheels
# and braking to a stop. The thesis's expectations: a small vertical cue on the approach,
# a heave cue when the wheels touch, a forward (nose-down) tilt while the brakes slow the
# aircraft, no limit reached.
# Brno-Tuřany (LKTB), runway 27, elevation 237 m. The SportStar's normal landing (its flight
# training supplement): flaps 30 deg, round-out from 7-10 m, power to idle half a metre up,
# touchdown on the mains, nose wheel lowered, then the brakes.
description: SportStar approach, flare, touchdown and braking on Brno-Tuřany runway 27
aircraft: ../aircraft/sportstar.yaml
washout: ../washout/classical.yaml
platform: ../platform/aeroworks-model.yaml
duration_s: 35
rate_hz: 40
initial:
  lat_deg: 49.1513
  lon_deg: 16.6944
  alt_m: 257               # 20 m above the runway
  ground_elevation_m: 237
  euler_deg: [0, 0, 276]
  airspeed_mps: 29         # 1.3 Vso: the stall with 30 deg of flap is 22.3 m/s
  trim: level
  flight_path_deg: -3      # the 3 deg glide path
  controls: {flaps_deg: 30}
inputs:
  # Round-out from about 6 m: back stick, and the power comes off.
  - {t_s: 9.5, control: elevator, ramp: -0.32, duration_s: 3}
  - {t_s: 9.5, control: throttle, ramp: 0.0, duration_s: 3}
  # On the mains (about 16 s): let the nose wheel down, then brake.
  - {t_s: 20, control: elevator, ramp: 0.0, duration_s: 1.5}
  - {t_s: 21.5, control: brakes, ramp: 1.0, duration_s: 1}
expect:
  - {column: out_of_range, max: 0}     # the thesis: no limit reached
  - {column: frozen, max: 0}           # no ground impact
