# AeroWorks six-servo desktop motion platform model (thesis 8.2, fig. 8.1).
#
# The thesis names the parts (six Savox SC-0352 servos on the base plate, rods to the upper
# platform, a Pololu Mini Maestro 12 on channels 0-5) but gives no dimensions. The numbers
# below are a plausible small geometry of that kind, not measurements: measure your model
# and edit them. Every length is in metres and every angle in degrees, measured in the
# platform world frame W (origin at the base centre, x forward, y right, z down; angles
# from +x towards +y, i.e. clockwise seen from above).
#
# How to measure:
#   base.radius_m       distance from the base centre to each servo output shaft
#   base.angles_deg     heading of each shaft from the base centre
#   platform.radius_m   distance from the upper-plate centre to each rod-end ball
#   platform.angles_deg heading of each ball (with the plate level and facing forward)
#   arm_length_m        shaft axis to horn ball, rod_length_m ball to ball
#   arm_plane_angle_deg heading in which each horn points when it is horizontal
# Servo i drives rod i from base joint i to upper joint i, on Maestro channel i.
name: AeroWorks desktop model (six Savox SC-0352 servos)

# The pilot's head (thesis 5.2.3) in the upper platform frame b: a small figure's head
# 80 mm above the plate centre (negative z is up).
head_offset_m: [0.0, 0.0, -0.080]

# Three servo pairs 120 deg apart, each pair 40 deg wide.
base:
  radius_m: 0.080
  angles_deg: [-20, 20, 100, 140, 220, 260]

# Six balls on the upper plate in pairs 30 deg wide, centred between the servo pairs
# (at 60, 180 and 300 deg): rod i leans from servo i towards the neighbouring pair.
platform:
  radius_m: 0.060
  angles_deg: [-45, 45, 75, 165, 195, 285]

# Bound on the dimensionless Jacobian condition number (Frobenius norm, rotational
# columns over the mean upper-joint radius); above it a pose counts as near-singular.
max_condition_number: 60

actuator:
  type: rotary_servo
  arm_length_m: 0.025
  rod_length_m: 0.110
  # Horn angle from horizontal, positive raising the ball; neutral is mid-range.
  min_angle_deg: -60
  max_angle_deg: 60
  # Savox SC-0352 at 6 V: 60 deg in 0.14 s (thesis 8.2.2) = 428.6 deg/s.
  max_speed_dps: 428.6
  # Not on the data sheet: reaches full speed in about 0.1 s.
  max_acceleration_dps2: 4000
  # Horns point away from their pair partner, along the tangent of the base circle.
  # Pulse: 1500 us at horizontal, 10 us per degree (a standard servo's 1000-2000 us over
  # about 100 deg); direction -1 where the servo is mounted mirrored.
  servos:
    - {arm_plane_angle_deg: -110, channel: 0, neutral_pulse_us: 1500, us_per_deg: 10.0, direction: 1, trim_us: 0}
    - {arm_plane_angle_deg: 110, channel: 1, neutral_pulse_us: 1500, us_per_deg: 10.0, direction: -1, trim_us: 0}
    - {arm_plane_angle_deg: 10, channel: 2, neutral_pulse_us: 1500, us_per_deg: 10.0, direction: 1, trim_us: 0}
    - {arm_plane_angle_deg: 230, channel: 3, neutral_pulse_us: 1500, us_per_deg: 10.0, direction: -1, trim_us: 0}
    - {arm_plane_angle_deg: 130, channel: 4, neutral_pulse_us: 1500, us_per_deg: 10.0, direction: 1, trim_us: 0}
    - {arm_plane_angle_deg: 350, channel: 5, neutral_pulse_us: 1500, us_per_deg: 10.0, direction: -1, trim_us: 0}
