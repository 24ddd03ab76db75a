# A full-size six-actuator motion base of the commercial 6DOF kind. Its single-axis
# excursions from neutral: surge -0.24/+0.28 m, sway +/-0.24 m, heave -0.20/+0.22 m, roll
# +/-20.9 deg, pitch -21.1/+26.5 deg, yaw +/-25.1 deg (as printed by
# `aeroworks ik --platform data/platform/full-size.yaml --workspace`).
# Lengths in metres, angles in degrees, in the platform world frame W (origin at the base
# centre, x forward, y right, z down; headings from +x towards +y). Leg i joins base joint
# i to upper joint i.
name: Full-size six-leg motion base (linear actuators)

# The pilot's eye point (thesis 5.2.3) in the upper platform frame b: 1.0 m above the
# upper joint plane (negative z is up), 0.1 m ahead of the centre.
head_offset_m: [0.1, 0.0, -1.0]

# Three joint pairs 120 deg apart, each pair 20 deg wide.
base:
  radius_m: 1.30
  angles_deg: [-10, 10, 110, 130, 230, 250]

# Upper joint pairs 20 deg wide centred between the base pairs (60, 180, 300 deg).
platform:
  radius_m: 0.55
  angles_deg: [-50, 50, 70, 170, 190, 290]

# Bound on the dimensionless Jacobian condition number (Frobenius norm, rotational
# columns over the mean upper-joint radius); above it a pose counts as near-singular.
max_condition_number: 60

actuator:
  type: linear
  # Joint-to-joint length; neutral is mid-stroke.
  min_length_m: 1.30
  max_length_m: 1.62
  max_speed_mps: 0.6
  max_acceleration_mps2: 6.0
