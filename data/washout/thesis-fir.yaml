# The thesis's washout filters (thesis 4.3): 9th-order windowed-sinc FIR filters designed
# for 40 Hz, with the Table 4.1 numbers read as Hz, as the thesis labels them. A 10-tap FIR
# at 40 Hz cannot realise cut-offs near 1 rad/s; this set is kept to compare its behaviour
# with classical.yaml and is only accepted at 40 Hz. The symmetric high-passes have two
# zeros at DC, so the position and the angles settle after a sustained input.
design_sample_rate_hz: 40
integrator: rectangular     # the running sum of thesis 4.1.3

translational:
  x:
    scale: 0.3
    limit_mps2: 0.35
    high_pass: {type: fir, order: 9, cutoff_hz: 2.5}
  y:
    scale: 0.3
    limit_mps2: 0.35
    high_pass: {type: fir, order: 9, cutoff_hz: 4.0}
  z:
    scale: 0.3
    limit_mps2: 0.35
    high_pass: {type: fir, order: 9, cutoff_hz: 4.0}

tilt:
  rate_limit_degps: 3.0
  angle_limit_deg: 5.0
  x:
    scale: 0.6
    limit_mps2: 0.85
    low_pass: {type: fir, order: 9, cutoff_hz: 5.0}
  y:
    scale: 0.6
    limit_mps2: 0.85
    low_pass: {type: fir, order: 9, cutoff_hz: 8.0}

rotational:
  roll:
    scale: 0.3
    limit_degps: 6.0
    high_pass: {type: fir, order: 9, cutoff_hz: 1.0}
  pitch:
    scale: 0.3
    limit_degps: 6.0
    high_pass: {type: fir, order: 9, cutoff_hz: 1.0}
  yaw:
    scale: 0.3
    limit_degps: 12.0
    high_pass: {type: fir, order: 9, cutoff_hz: 1.0}
