# Roll rotations (thesis 8.7.4): roll one way, hold about 6 s, roll back the other way.
# The platform rolls in the direction of each onset, returns towards neutral while the
# rate is steady, and tilts the opposite way when a roll stops.
description: SportStar rolls left, holds, rolls right, from trimmed cruise
aircraft: ../aircraft/sportstar.yaml
washout: ../washout/classical.yaml
platform: ../platform/aeroworks-model.yaml
duration_s: 30
rate_hz: 40
initial:
  lat_deg: 49.1513
  lon_deg: 16.6944
  alt_m: 1000
  euler_deg: [0, 0, 90]
  airspeed_mps: 50
  trim: level
inputs:
  - {t_s: 5, control: aileron, step: 0.3, duration_s: 2}   # right aileron down: roll left
  - {t_s: 13, control: aileron, step: -0.3, duration_s: 2}  # roll back to the right
expect:
  - {column: frozen, max: 0}
