# Trimmed level cruise with no input: the aircraft holds its state and the platform sits
# at neutral (after engaging), the reference against which every other cue is judged.
description: SportStar trimmed cruise at 1000 m, 50 m/s, no input
aircraft: ../aircraft/sportstar.yaml
washout: ../washout/classical.yaml
platform: ../platform/aeroworks-model.yaml
duration_s: 60
rate_hz: 40
initial:
  lat_deg: 49.1513
  lon_deg: 16.6944
  alt_m: 1000
  euler_deg: [0, 0, 90]
  airspeed_mps: 50
  trim: level
expect:
  - {column: alt_m, min: 995, max: 1005}
  - {column: out_of_range, max: 0}
