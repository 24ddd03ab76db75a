# Classical washout for a commercial six-DOF motion base (data/platform/full-size.yaml),
# tuned to keep within +/-0.25 m surge and sway, +/-0.18 m heave and +/-21 deg roll and
# pitch: inside the base's excursions, with a margin. Table 4.1 break frequencies (rad/s),
# third-order translational high-passes (Reid & Nahon 1985) so a sustained specific force
# leaves no position offset. Limits bound the worst case as in classical.yaml.
integrator: trapezoidal

translational:
  x:
    scale: 0.6
    limit_mps2: 1.25
    high_pass: {type: prototype, order: 3, omega_n_radps: 2.5, zeta: 1.0, omega_b_radps: 0.5}
  y:
    scale: 0.6
    limit_mps2: 2.8
    high_pass: {type: prototype, order: 3, omega_n_radps: 4.0, zeta: 1.0, omega_b_radps: 0.5}
  z:
    scale: 0.6
    limit_mps2: 2.0
    high_pass: {type: prototype, order: 3, omega_n_radps: 4.0, zeta: 1.0, omega_b_radps: 0.5}

tilt:
  rate_limit_degps: 3.0
  angle_limit_deg: 14.0
  x:
    scale: 0.8
    limit_mps2: 2.4
    low_pass: {type: prototype, order: 2, omega_n_radps: 5.0, zeta: 1.0}
  y:
    scale: 0.8
    limit_mps2: 2.4
    low_pass: {type: prototype, order: 2, omega_n_radps: 8.0, zeta: 1.0}

rotational:
  roll:
    scale: 0.6
    limit_degps: 9.0
    high_pass: {type: prototype, order: 2, omega_n_radps: 1.0, zeta: 1.0}
  pitch:
    scale: 0.6
    limit_degps: 9.0
    high_pass: {type: prototype, order: 2, omega_n_radps: 1.0, zeta: 1.0}
  yaw:
    scale: 0.6
    limit_degps: 20.0
    high_pass: {type: prototype, order: 2, omega_n_radps: 1.0, zeta: 1.0}
