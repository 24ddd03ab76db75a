# F-16 of Stevens & Lewis, "Aircraft Control and Simulation", 3rd ed., section 3.5 and
# appendix A (the model their published trims and linear models come from).
# Sources: the textbook tables and build-up as transcribed in shared/reference/f16/
# (tables.yaml, README.md). Aerodynamic tables keep the textbook's degrees (variables
# *_deg); everything else is SI, converted once here (1 ft = 0.3048 m, 1 slug = 14.5939 kg,
# 1 lbf = 4.44822 N). Every table extends its end intervals linearly, as the textbook code.
#
# Reference frame: origin at the leading edge of the mean aerodynamic chord, x forward,
# y right, z down. The textbook's reference CG (0.35 c) is the aerodynamic reference point,
# so its Cm and Cn moment-transfer terms CZ (xcgr - xcg) and -CY (xcgr - xcg) c/b come
# from r x F (thesis eq. 6.20) when mass.cg_m moves.
name: F-16 (Stevens & Lewis)
earth:
  model: flat
  gravity_mps2: 9.805416   # 32.17 ft/s^2, the textbook's g
atmosphere:
  model: stevens-lewis   # T = 519 (1 - 0.703e-5 h) R, rho = 2.377e-3 (...)^4.14 slug/ft^3
mass:
  mass_kg: 9295.441   # 636.94 slug: W = 20490.45 lbf at g = 32.17 ft/s^2
  cg_m: [-1.207618, 0.0, 0.0]   # xcg = 0.35 c
  inertia:   # slug ft^2 -> kg m^2 (x 1.355818); Ixz is the product integral of x z dm
    ixx_kgm2: 12874.85   # 9496
    iyy_kgm2: 75673.62   # 55814
    izz_kgm2: 85552.11   # 63100
    ixz_kgm2: 1331.413   # 982
pilot_head_m: [4.5720, 0.0, -0.9144]   # estimate: cockpit about 15 ft ahead of the CG, 3 ft above
reference:
  wing_area_m2: 27.870912   # 300 ft^2
  span_m: 9.1440   # 30 ft
  chord_m: 3.450336   # 11.32 ft
  aero_reference_m: [-1.207618, 0.0, 0.0]   # xcgr = 0.35 c
  mac_leading_edge_m: [0.0, 0.0, 0.0]   # the frame's origin
aerodynamics:
  force_axes: body
  moment_axes: body
  coefficients:
    # CX = cx(alpha, el) + (c q / 2V) CXq(alpha)
    CX:
      - name: cx_alpha_elevator
        factors:
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
                - {variable: elevator_deg, breakpoints: [-24, -12, 0, 12, 24]}
              values:
                - [-0.099, -0.048, -0.022, -0.04, -0.083]
                - [-0.081, -0.038, -0.02, -0.038, -0.073]
                - [-0.081, -0.04, -0.021, -0.039, -0.076]
                - [-0.063, -0.021, -0.004, -0.025, -0.072]
                - [-0.025, 0.016, 0.032, 0.006, -0.046]
                - [0.044, 0.083, 0.094, 0.062, 0.012]
                - [0.097, 0.127, 0.128, 0.087, 0.024]
                - [0.113, 0.137, 0.13, 0.085, 0.025]
                - [0.145, 0.162, 0.154, 0.1, 0.043]
                - [0.167, 0.177, 0.161, 0.11, 0.053]
                - [0.174, 0.179, 0.155, 0.104, 0.047]
                - [0.166, 0.167, 0.138, 0.091, 0.04]
      - name: CXq
        factors:
          - {variable: q_hat}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
              values: [-0.267, -0.11, 0.308, 1.34, 2.08, 2.91, 2.76, 2.05, 1.5, 1.49, 1.83, 1.21]
    # CY = -0.02 beta + 0.021 (ail/20) + 0.086 (rdr/30) + (b/2V)(CYr r + CYp p)
    CY:
      - name: CYbeta
        factors:
          - {constant: -0.02}
          - {variable: beta_deg}
      - name: CYail
        factors:
          - {constant: 0.00105}
          - {variable: aileron_deg}
      - name: CYrdr
        factors:
          - {constant: 0.002866666667}
          - {variable: rudder_deg}
      - name: CYr
        factors:
          - {variable: r_hat}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
              values: [0.882, 0.852, 0.876, 0.958, 0.962, 0.974, 0.819, 0.483, 0.59, 1.21, -0.493, -1.04]
      - name: CYp
        factors:
          - {variable: p_hat}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
              values: [-0.108, -0.108, -0.188, 0.11, 0.258, 0.226, 0.344, 0.362, 0.611, 0.529, 0.298, -0.227]
    # CZ = cz(alpha) (1 - (beta/57.3)^2) - 0.19 (el/25) + (c q / 2V) CZq(alpha)
    CZ:
      - name: cz_alpha_beta
        factors:
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
              values: [0.77, 0.241, -0.1, -0.416, -0.731, -1.053, -1.366, -1.646, -1.917, -2.12, -2.248, -2.229]
          - {polynomial: beta_deg, coefficients: [1, 0, -0.0003045725477]}
      - name: CZel
        factors:
          - {constant: -0.0076}
          - {variable: elevator_deg}
      - name: CZq
        factors:
          - {variable: q_hat}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
              values: [-8.8, -25.8, -28.9, -31.4, -31.2, -30.7, -27.7, -28.2, -29, -29.8, -38.3, -35.3]
    # Cl = sign(beta) cl(alpha, |beta|) + dlda (ail/20) + dldr (rdr/30) + (b/2V)(Clr r + Clp p)
    Cl:
      - name: cl_alpha_beta
        factors:
          - {sign: beta_deg}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
                - {variable: abs_beta_deg, breakpoints: [0, 5, 10, 15, 20, 25, 30]}
              values:
                - [0, -0.001, -0.003, -0.001, 0, 0.007, 0.009]
                - [0, -0.004, -0.009, -0.01, -0.01, -0.01, -0.011]
                - [0, -0.008, -0.017, -0.02, -0.022, -0.023, -0.023]
                - [0, -0.012, -0.024, -0.03, -0.034, -0.034, -0.037]
                - [0, -0.016, -0.03, -0.039, -0.047, -0.049, -0.05]
                - [0, -0.019, -0.034, -0.044, -0.046, -0.046, -0.047]
                - [0, -0.02, -0.04, -0.05, -0.059, -0.068, -0.074]
                - [0, -0.02, -0.037, -0.049, -0.061, -0.071, -0.079]
                - [0, -0.015, -0.016, -0.023, -0.033, -0.06, -0.091]
                - [0, -0.008, -0.002, -0.006, -0.036, -0.058, -0.076]
                - [0, -0.013, -0.01, -0.014, -0.035, -0.062, -0.077]
                - [0, -0.015, -0.019, -0.027, -0.035, -0.059, -0.076]
      - name: Clail
        factors:
          - {constant: 0.05}
          - {variable: aileron_deg}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
                - {variable: beta_deg, breakpoints: [-30, -20, -10, 0, 10, 20, 30]}
              values:
                - [-0.041, -0.041, -0.042, -0.04, -0.043, -0.044, -0.043]
                - [-0.052, -0.053, -0.053, -0.052, -0.049, -0.048, -0.049]
                - [-0.053, -0.053, -0.052, -0.051, -0.048, -0.048, -0.047]
                - [-0.056, -0.053, -0.051, -0.052, -0.049, -0.047, -0.045]
                - [-0.05, -0.05, -0.049, -0.048, -0.043, -0.042, -0.042]
                - [-0.056, -0.051, -0.049, -0.048, -0.042, -0.041, -0.037]
                - [-0.082, -0.066, -0.043, -0.042, -0.042, -0.02, -0.003]
                - [-0.059, -0.043, -0.035, -0.037, -0.036, -0.028, -0.013]
                - [-0.042, -0.038, -0.026, -0.031, -0.025, -0.013, -0.01]
                - [-0.038, -0.027, -0.016, -0.026, -0.021, -0.014, -0.003]
                - [-0.027, -0.023, -0.018, -0.017, -0.016, -0.011, -0.007]
                - [-0.017, -0.016, -0.014, -0.012, -0.011, -0.01, -0.008]
      - name: Clrdr
        factors:
          - {constant: 0.03333333333}
          - {variable: rudder_deg}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
                - {variable: beta_deg, breakpoints: [-30, -20, -10, 0, 10, 20, 30]}
              values:
                - [0.005, 0.007, 0.013, 0.018, 0.015, 0.021, 0.023]
                - [0.017, 0.016, 0.013, 0.015, 0.014, 0.011, 0.01]
                - [0.014, 0.014, 0.011, 0.015, 0.013, 0.01, 0.011]
                - [0.01, 0.014, 0.012, 0.014, 0.013, 0.011, 0.011]
                - [-0.005, 0.013, 0.011, 0.014, 0.012, 0.01, 0.011]
                - [0.009, 0.009, 0.009, 0.014, 0.011, 0.009, 0.01]
                - [0.019, 0.012, 0.008, 0.014, 0.011, 0.008, 0.008]
                - [0.005, 0.005, 0.005, 0.015, 0.01, 0.01, 0.01]
                - [0, 0, -0.002, 0.013, 0.008, 0.006, 0.006]
                - [-0.005, 0.004, 0.005, 0.011, 0.008, 0.005, 0.014]
                - [-0.011, 0.009, 0.003, 0.006, 0.007, 0, 0.02]
                - [0.008, 0.007, 0.005, 0.001, 0.003, 0.001, 0]
      - name: Clr
        factors:
          - {variable: r_hat}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
              values: [-0.126, -0.026, 0.063, 0.113, 0.208, 0.23, 0.319, 0.437, 0.68, 0.1, 0.447, -0.33]
      - name: Clp
        factors:
          - {variable: p_hat}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
              values: [-0.36, -0.359, -0.443, -0.42, -0.383, -0.375, -0.329, -0.294, -0.23, -0.21, -0.12, -0.1]
    # Cm = cm(alpha, el) + (c q / 2V) Cmq(alpha)   (+ CZ (xcgr - xcg) from r x F)
    Cm:
      - name: cm_alpha_elevator
        factors:
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
                - {variable: elevator_deg, breakpoints: [-24, -12, 0, 12, 24]}
              values:
                - [0.205, 0.081, -0.046, -0.174, -0.259]
                - [0.168, 0.077, -0.02, -0.145, -0.202]
                - [0.186, 0.107, -0.009, -0.121, -0.184]
                - [0.196, 0.11, -0.005, -0.127, -0.193]
                - [0.213, 0.11, -0.006, -0.129, -0.199]
                - [0.251, 0.141, 0.01, -0.102, -0.15]
                - [0.245, 0.127, 0.006, -0.097, -0.16]
                - [0.238, 0.119, -0.001, -0.113, -0.167]
                - [0.252, 0.133, 0.014, -0.087, -0.104]
                - [0.231, 0.108, 0, -0.084, -0.076]
                - [0.198, 0.081, -0.013, -0.069, -0.041]
                - [0.192, 0.093, 0.032, -0.006, -0.005]
      - name: Cmq
        factors:
          - {variable: q_hat}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
              values: [-7.21, -5.4, -5.23, -5.26, -6.11, -6.64, -5.69, -6, -6.2, -6.4, -6.6, -6]
    # Cn = sign(beta) cn(alpha, |beta|) + dnda (ail/20) + dndr (rdr/30) + (b/2V)(Cnr r + Cnp p)
    #      (- CY (xcgr - xcg) c/b from r x F)
    Cn:
      - name: cn_alpha_beta
        factors:
          - {sign: beta_deg}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
                - {variable: abs_beta_deg, breakpoints: [0, 5, 10, 15, 20, 25, 30]}
              values:
                - [0, 0.018, 0.038, 0.056, 0.064, 0.074, 0.079]
                - [0, 0.019, 0.042, 0.057, 0.077, 0.086, 0.09]
                - [0, 0.018, 0.042, 0.059, 0.076, 0.093, 0.106]
                - [0, 0.019, 0.042, 0.058, 0.074, 0.089, 0.106]
                - [0, 0.019, 0.043, 0.058, 0.073, 0.08, 0.096]
                - [0, 0.018, 0.039, 0.053, 0.057, 0.062, 0.08]
                - [0, 0.013, 0.03, 0.032, 0.029, 0.049, 0.068]
                - [0, 0.007, 0.017, 0.012, 0.007, 0.022, 0.03]
                - [0, 0.004, 0.004, 0.002, 0.012, 0.028, 0.064]
                - [0, -0.014, -0.035, -0.046, -0.034, -0.012, 0.015]
                - [0, -0.017, -0.047, -0.071, -0.065, -0.002, 0.011]
                - [0, -0.033, -0.057, -0.073, -0.041, -0.013, -0.001]
      - name: Cnail
        factors:
          - {constant: 0.05}
          - {variable: aileron_deg}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
                - {variable: beta_deg, breakpoints: [-30, -20, -10, 0, 10, 20, 30]}
              values:
                - [0.001, 0.002, -0.006, -0.011, -0.015, -0.024, -0.022]
                - [-0.027, -0.014, -0.008, -0.011, -0.015, -0.01, 0.002]
                - [-0.017, -0.016, -0.006, -0.01, -0.014, -0.004, -0.003]
                - [-0.013, -0.016, -0.006, -0.009, -0.012, -0.002, -0.005]
                - [-0.012, -0.014, -0.005, -0.008, -0.011, -0.001, -0.003]
                - [-0.016, -0.019, -0.008, -0.006, -0.008, 0.003, -0.001]
                - [0.001, -0.021, -0.005, 0, -0.002, 0.014, -0.009]
                - [0.017, 0.002, 0.007, 0.004, 0.002, 0.006, -0.009]
                - [0.011, 0.012, 0.004, 0.007, 0.006, -0.001, -0.001]
                - [0.017, 0.015, 0.007, 0.01, 0.012, 0.004, 0.003]
                - [0.008, 0.015, 0.006, 0.004, 0.011, 0.004, -0.002]
                - [0.016, 0.011, 0.006, 0.01, 0.011, 0.006, 0.001]
      - name: Cnrdr
        factors:
          - {constant: 0.03333333333}
          - {variable: rudder_deg}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
                - {variable: beta_deg, breakpoints: [-30, -20, -10, 0, 10, 20, 30]}
              values:
                - [-0.018, -0.028, -0.037, -0.048, -0.043, -0.052, -0.062]
                - [-0.052, -0.051, -0.041, -0.045, -0.044, -0.034, -0.034]
                - [-0.052, -0.043, -0.038, -0.045, -0.041, -0.036, -0.027]
                - [-0.052, -0.046, -0.04, -0.045, -0.041, -0.036, -0.028]
                - [-0.054, -0.045, -0.04, -0.044, -0.04, -0.035, -0.027]
                - [-0.049, -0.049, -0.038, -0.045, -0.038, -0.028, -0.027]
                - [-0.059, -0.057, -0.037, -0.047, -0.034, -0.024, -0.023]
                - [-0.051, -0.052, -0.03, -0.048, -0.035, -0.023, -0.023]
                - [-0.03, -0.03, -0.027, -0.049, -0.035, -0.02, -0.019]
                - [-0.037, -0.033, -0.024, -0.045, -0.029, -0.016, -0.009]
                - [-0.026, -0.03, -0.019, -0.033, -0.022, -0.01, -0.025]
                - [-0.013, -0.008, -0.013, -0.016, -0.009, -0.014, -0.01]
      - name: Cnr
        factors:
          - {variable: r_hat}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
              values: [-0.38, -0.363, -0.378, -0.386, -0.37, -0.453, -0.55, -0.582, -0.595, -0.637, -1.02, -0.84]
      - name: Cnp
        factors:
          - {variable: p_hat}
          - table:
              out_of_range: extrapolate
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
              values: [0.061, 0.052, 0.052, -0.012, -0.013, -0.024, 0.05, 0.15, 0.13, 0.158, 0.24, 0.15]
propulsion:
  engines:
    - name: F100
      type: jet
      # Thrust along body x through the reference CG (the textbook model has no thrust moment).
      thrust_line:
        position_m: [-1.207618, 0.0, 0.0]
        pitch_angle_deg: 0.0
        yaw_angle_deg: 0.0
      rotor_momentum_kgm2ps: [216.931, 0.0, 0.0]   # 160 slug ft^2/s along body x
      # Commanded power (percent) from throttle: 64.94 thtl below 0.77, 217.38 thtl - 117.38
      # above (the two lines meet at 0.77; this curve is exact on both).
      power_gearing:
        throttle: [0.0, 0.77, 1.0]
        power_percent: [0.0, 50.003800, 100.0]
      # First-order power lag of the textbook: dP/dt = k (Pc' - P) with the rules of
      # shared/reference/f16/README.md (rate 5 1/s above 50 %, 1/rtau(dp) below).
      power_lag: stevens-lewis
      # Thrust tables over altitude and Mach (idle, military, maximum afterburner):
      # below 50 % power idle + (mil - idle) P/50, above mil + (max - mil)(P - 50)/50.
      thrust:
        out_of_range: extrapolate
        idle:
          altitude_ft: [0, 10000, 20000, 30000, 40000, 50000]
          mach: [0, 0.2, 0.4, 0.6, 0.8, 1]
          thrust_lbf:   # one row per altitude
            - [1060, 635, 60, -1020, -2700, -3600]
            - [670, 425, 25, -710, -1900, -1400]
            - [880, 690, 345, -300, -1300, -595]
            - [1140, 1010, 755, 350, -247, -342]
            - [1500, 1330, 1130, 910, 600, -200]
            - [1860, 1700, 1525, 1360, 1100, 700]
        mil:
          altitude_ft: [0, 10000, 20000, 30000, 40000, 50000]
          mach: [0, 0.2, 0.4, 0.6, 0.8, 1]
          thrust_lbf:   # one row per altitude
            - [12680, 12680, 12610, 12640, 12390, 11680]
            - [9150, 9150, 9312, 9839, 10176, 9848]
            - [6200, 6313, 6610, 7090, 7750, 8050]
            - [3950, 4040, 4290, 4660, 5320, 6100]
            - [2450, 2470, 2600, 2840, 3250, 3800]
            - [1400, 1400, 1560, 1660, 1930, 2310]
        max:
          altitude_ft: [0, 10000, 20000, 30000, 40000, 50000]
          mach: [0, 0.2, 0.4, 0.6, 0.8, 1]
          thrust_lbf:   # one row per altitude
            - [20000, 21420, 22700, 24240, 26070, 28886]
            - [15000, 15700, 16860, 18910, 21075, 23319]
            - [10800, 11225, 12250, 13760, 15975, 18300]
            - [7000, 7323, 8154, 9285, 11115, 13484]
            - [4000, 4435, 5000, 5700, 6860, 8642]
            - [2500, 2600, 2835, 3215, 3950, 5057]
controls:
  # Deflection limits of the textbook model; it has no actuator dynamics (time constants 0).
  elevator: {max_deg: 25.0, time_constant_s: 0.0}
  aileron: {max_deg: 21.5, time_constant_s: 0.0}
  rudder: {max_deg: 30.0, time_constant_s: 0.0}
  pitch_trim: {max_deg: 25.0}
