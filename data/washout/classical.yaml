# Classical washout (thesis Fig. 4.5, Reid & Nahon 1985) for the small six-servo platform
# of the thesis: about +/-3 cm of head travel and +/-10 deg of roll and pitch.
# IIR filters from continuous-time prototypes (bilinear transform with pre-warping), so the
# set works at any frame rate from 10 to 2000 Hz. Break frequencies follow Table 4.1
# (rad/s) where the reach allows; the translational ones are raised to 4 rad/s because
# 3 cm is a tenth of what the classical values assume. The limits bound the worst case:
# |position| <= limit x (L1 norm of the high-pass + double-integrator impulse response),
# checked by tests/cueing/test_washout_files.cpp.
integrator: trapezoidal

translational:
  x:
    scale: 0.3
    limit_mps2: 0.35
    high_pass: {type: prototype, order: 3, omega_n_radps: 4.0, zeta: 1.0, omega_b_radps: 1.0}
  y:
    scale: 0.3
    limit_mps2: 0.35
    high_pass: {type: prototype, order: 3, omega_n_radps: 4.0, zeta: 1.0, omega_b_radps: 1.0}
  z:
    scale: 0.3
    limit_mps2: 0.35
    high_pass: {type: prototype, order: 3, omega_n_radps: 4.0, zeta: 1.0, omega_b_radps: 1.0}

tilt:
  rate_limit_degps: 3.0     # below the rotation-perception threshold
  angle_limit_deg: 5.0
  x:                        # f_x -> pitch
    scale: 0.6
    limit_mps2: 0.85
    low_pass: {type: prototype, order: 2, omega_n_radps: 5.0, zeta: 1.0}
  y:                        # f_y -> roll
    scale: 0.6
    limit_mps2: 0.85
    low_pass: {type: prototype, order: 2, omega_n_radps: 8.0, zeta: 1.0}

rotational:
  roll:
    scale: 0.3
    limit_degps: 6.0
    high_pass: {type: prototype, order: 2, omega_n_radps: 1.0, zeta: 1.0}
  pitch:
    scale: 0.3
    limit_degps: 6.0
    high_pass: {type: prototype, order: 2, omega_n_radps: 1.0, zeta: 1.0}
  yaw:
    scale: 0.3
    limit_degps: 12.0
    high_pass: {type: prototype, order: 2, omega_n_radps: 1.0, zeta: 1.0}
