# High-frequency vibrations (thesis 8.7.2): runway rumble, then turbulence. The take-off of
# takeoff.yaml on a rough grass-like runway (a 1.5 cm, 5 m profile: 3-5 Hz at rotation
# speed), then light Dryden turbulence, translational and rotational, from 10 s after
# lift-off (moderate turbulence, whose roll gusts reach 7 deg/s rms at 20 m over an 8.65 m
# span, rolls the light aircraft past the desktop platform's limits). The thesis's
# expectations: high-frequency cues in heave and, smaller, in surge, passed by the
# high-pass filters to the platform's z and x; the tilt channel, behind its low-pass
# filter and rate limit, unaffected.
description: SportStar take-off on a rough runway, then a climb in light turbulence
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
runway: {roughness_amplitude_m: 0.015, roughness_wavelength_m: 5}
events:
  - {t_s: 5, event: release_brakes}
  - {t_s: 35, event: turbulence, level: light}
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
