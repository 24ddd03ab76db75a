# Cessna 172P as JSBSim's public c172p model describes it (JSBSim-Team/jsbsim, c172p.xml,
# engine eng_io320.xml, propeller prop_75in2f.xml; transcribed from shared/reference/c172p/).
# Converted once: JSBSim's structural frame (inches, x aft, y right, z up) to this project's
# reference frame (m, x forward, y right, z down) with the same origin; ft, lbf, slug to SI.
# JSBSim coefficient signs are kept except the aileron's: JSBSim's left-aileron-pos-rad is
# positive trailing edge down (rolling right), this project's aileron is positive with the
# right aileron down (rolling left), so ClDa and Cnda change sign.
# Differences from JSBSim, stated: no stall hysteresis (CLwbh uses its unstalled column),
# free-stream qbar for Cmde and Cndr (JSBSim adds the propeller's induced velocity), no
# helical-tip-Mach correction of C_T and C_P (tip Mach stays below its 0.85 breakpoint),
# no manifold-pressure lag (JSBSim: 1 s), no engine start or stop (the engine always runs,
# at the mixture given below), flaps as a first-order lag instead of JSBSim's kinematic
# traverse.
name: Cessna 172P (JSBSim c172p)
earth:
  model: wgs84
atmosphere:
  model: isa
mass:
  # JSBSim's default loading: empty 1500 lb at (41, 0, 36.5) in, pilot 180 lb at
  # (36, -14, 24) in, two tanks of 100 lb at (56, -/+112, 59.4) in: 1880 lb.
  mass_kg: 852.7537   # 1880 lb
  cg_m: [-1.06977, -0.03405, -0.95858]   # (42.117, -1.340, 37.739) in
  inertia:   # JSBSim's empty-aircraft tensor plus the point masses about the loaded CG
    ixx_kgm2: 2065.441   # 1523.4 slug ft^2
    iyy_kgm2: 1875.586   # 1383.4
    izz_kgm2: 3422.867   # 2524.6
    ixz_kgm2: 22.027   # 16.25 slug ft^2; products are integrals (x z dm), body axes
    # The off-centre pilot gives x y and y z products too; they change sign from JSBSim's
    # structural frame, whose x and z point the other way.
    ixy_kgm2: -5.168   # -3.81
    iyz_kgm2: -10.861   # -8.01
# The gear's springs and friction make the equations stiff on the ground: BDF with Newton.
integrator: {method: bdf, rtol: 1.0e-6, atol: 1.0e-6}
pilot_head_m: [-0.93980, 0.00000, -1.21920]   # JSBSim EYEPOINT (37, 0, 48) in
reference:
  wing_area_m2: 16.165129   # 174 ft^2
  span_m: 10.911840   # 35.8 ft
  chord_m: 1.493520   # 4.9 ft
  aero_reference_m: [-1.09728, 0.00000, -1.50876]   # AERORP (43.2, 0, 59.4) in
aerodynamics:
  # JSBSim's DRAG, SIDE and LIFT axes are the wind axes; its moments are body axes.
  force_axes: wind
  moment_axes: body
  # JSBSim takes alpha-dot from the equations of motion; here a 20 ms filter estimates it.
  alpha_dot_time_constant_s: 0.02
  coefficients:
    CD:
      - name: CDo
        factors:
          - {constant: 0.027}
      - name: CDDf
        factors:
          - table:
              axes:
                - {variable: height_agl_over_span, breakpoints: [0, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.1]}
              values: [0.48, 0.515, 0.629, 0.709, 0.815, 0.882, 0.928, 0.962, 0.988, 1, 1, 1, 1]
          - table:
              axes:
                - {variable: flaps_deg, breakpoints: [0, 10, 20, 30]}
              values: [0, 0.007, 0.012, 0.018]
      - name: CDwbh
        factors:
          - table:
              axes:
                - {variable: height_agl_over_span, breakpoints: [0, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.1]}
              values: [0.48, 0.515, 0.629, 0.709, 0.815, 0.882, 0.928, 0.962, 0.988, 1, 1, 1, 1]
          - table:
              axes:
                - {variable: alpha_rad, breakpoints: [-0.0873, -0.0698, -0.0524, -0.0349, -0.0175, 0, 0.0175, 0.0349, 0.0524, 0.0698, 0.0873, 0.1047, 0.1222, 0.1396, 0.1571, 0.1745, 0.192, 0.2094, 0.2269, 0.2443, 0.2618, 0.2793, 0.2967, 0.3142, 0.3316, 0.3491]}
                - {variable: flaps_deg, breakpoints: [0, 10, 20, 30]}
              values:
                - [0.0041, 0, 0.0005, 0.0014]
                - [0.0013, 0.0004, 0.0025, 0.0041]
                - [0.0001, 0.0023, 0.0059, 0.0084]
                - [0.0003, 0.0057, 0.0108, 0.0141]
                - [0.002, 0.0105, 0.0172, 0.0212]
                - [0.0052, 0.0168, 0.0251, 0.0299]
                - [0.0099, 0.0248, 0.0346, 0.0402]
                - [0.0162, 0.0342, 0.0457, 0.0521]
                - [0.024, 0.0452, 0.0583, 0.0655]
                - [0.0334, 0.0577, 0.0724, 0.0804]
                - [0.0442, 0.0718, 0.0881, 0.0968]
                - [0.0566, 0.0874, 0.1053, 0.1148]
                - [0.0706, 0.1045, 0.124, 0.1343]
                - [0.086, 0.1232, 0.1442, 0.1554]
                - [0.0962, 0.1353, 0.1573, 0.169]
                - [0.1069, 0.1479, 0.1708, 0.183]
                - [0.118, 0.161, 0.1849, 0.1975]
                - [0.1298, 0.1746, 0.1995, 0.2126]
                - [0.1424, 0.1892, 0.2151, 0.2286]
                - [0.1565, 0.2054, 0.2323, 0.2464]
                - [0.1727, 0.224, 0.2521, 0.2667]
                - [0.1782, 0.2302, 0.2587, 0.2735]
                - [0.1716, 0.2227, 0.2507, 0.2653]
                - [0.1618, 0.2115, 0.2388, 0.2531]
                - [0.1475, 0.1951, 0.2214, 0.2351]
                - [0.1097, 0.1512, 0.1744, 0.1866]
      - name: CDDe
        factors:
          - {constant: 0.06}
          - {abs: elevator_rad}
      - name: CDbeta
        factors:
          - {constant: 0.17}
          - {abs: beta_rad}
    CY:
      - name: CYb
        factors:
          - table:
              axes:
                - {variable: beta_rad, breakpoints: [-0.349, 0, 0.349]}
                - {variable: flaps_deg, breakpoints: [0, 30]}
              values:
                - [0.137, 0.106]
                - [0, 0]
                - [-0.137, -0.106]
      - name: CYdr
        factors:
          - {constant: 0.187}
          - {variable: rudder_rad}
      - name: CYp
        factors:
          - {variable: p_hat}
          - table:
              axes:
                - {variable: alpha_rad, breakpoints: [0, 0.094]}
                - {variable: flaps_deg, breakpoints: [0, 30]}
              values:
                - [-0.075, -0.161]
                - [-0.145, -0.231]
      - name: CYr
        factors:
          - {variable: r_hat}
          - table:
              axes:
                - {variable: alpha_rad, breakpoints: [0, 0.094]}
                - {variable: flaps_deg, breakpoints: [0, 30]}
              values:
                - [0.214, 0.162]
                - [0.267, 0.215]
    CL:
      # unstalled column (stall-hyst-norm 0) of JSBSim's CLwbh(alpha, hysteresis)
      - name: CLwbh
        factors:
          - table:
              axes:
                - {variable: height_agl_over_span, breakpoints: [0, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.1]}
              values: [1.203, 1.127, 1.09, 1.073, 1.046, 1.055, 1.019, 1.013, 1.008, 1.006, 1.003, 1.002, 1]
          - table:
              axes:
                - {variable: alpha_rad, breakpoints: [-0.09, 0, 0.09, 0.1, 0.12, 0.14, 0.16, 0.17, 0.19, 0.21, 0.24, 0.26, 0.28, 0.3, 0.32, 0.34, 0.36]}
              values: [-0.22, 0.25, 0.73, 0.83, 0.92, 1.02, 1.08, 1.13, 1.19, 1.25, 1.35, 1.44, 1.47, 1.43, 1.38, 1.3, 1.15]
      - name: CLDf
        factors:
          - table:
              axes:
                - {variable: height_agl_over_span, breakpoints: [0, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.1]}
              values: [1.203, 1.127, 1.09, 1.073, 1.046, 1.055, 1.019, 1.013, 1.008, 1.006, 1.003, 1.002, 1]
          - table:
              axes:
                - {variable: flaps_deg, breakpoints: [0, 10, 20, 30]}
              values: [0, 0.2, 0.3, 0.35]
      - name: CLDe
        factors:
          - {constant: 0.43}
          - {variable: elevator_rad}
      - name: CLadot
        factors:
          - {constant: 1.7}
          - {variable: alpha_dot_hat}
      - name: CLq
        factors:
          - {constant: 3.9}
          - {variable: q_hat}
    Cl:
      - name: Clb
        factors:
          - table:
              axes:
                - {variable: beta_rad, breakpoints: [-0.349, 0, 0.349]}
              values: [0.0322, 0, -0.0322]
      - name: Clp
        factors:
          - {constant: -0.484}
          - {variable: p_hat}
      - name: Clr
        factors:
          - {variable: r_hat}
          - table:
              axes:
                - {variable: alpha_rad, breakpoints: [0, 0.094]}
                - {variable: flaps_deg, breakpoints: [0, 30]}
              values:
                - [0.0798, 0.1246]
                - [0.1869, 0.2317]
      # JSBSim +0.229 per left-aileron-pos-rad
      - name: ClDa
        factors:
          - {constant: -0.229}
          - {variable: aileron_rad}
      - name: Cldr
        factors:
          - {constant: 0.0147}
          - {variable: rudder_rad}
    Cm:
      - name: Cmo
        factors:
          - {constant: 0.1}
      - name: Cmalpha
        factors:
          - {constant: -1.8}
          - {variable: alpha_rad}
      - name: Cmq
        factors:
          - {constant: -12.4}
          - {variable: q_hat}
      - name: Cmadot
        factors:
          - {constant: -7.27}
          - {variable: alpha_dot_hat}
      - name: Cmde
        factors:
          - {constant: -1.122}
          - {variable: elevator_rad}
      - name: Cmdf
        factors:
          - table:
              axes:
                - {variable: flaps_deg, breakpoints: [0, 10, 20, 30]}
              values: [0, -0.0654, -0.0981, -0.114]
    Cn:
      - name: Cnb
        factors:
          - table:
              axes:
                - {variable: beta_rad, breakpoints: [-0.349, 0, 0.349]}
              values: [-0.0205, 0, 0.0205]
      - name: Cnp
        factors:
          - {constant: -0.0278}
          - {variable: p_hat}
      - name: Cnr
        factors:
          - {constant: -0.0937}
          - {variable: r_hat}
      # JSBSim -0.0053 per left-aileron-pos-rad
      - name: Cnda
        factors:
          - {constant: 0.0053}
          - {variable: aileron_rad}
      - name: Cndr
        factors:
          - {constant: -0.043}
          - {variable: rudder_rad}
propulsion:
  engines:
    - name: Lycoming IO-320 with 75 in fixed-pitch propeller
      type: piston
      rated_rpm: 2700   # maxrpm
      # JSBSim's FGPiston engine with eng_io320.xml's values; the keys that file does not
      # set take FGPiston's defaults (marked 'default'). eng_io320.xml's maxhp (160) and
      # minthrottle (0.1) do not enter the model: FGPiston derives its fuel consumption
      # from maxhp only when no bsfc is given, and its intake model uses the throttle
      # position itself. With bsfc 0.32 the engine gives about 216 hp at 2700 rpm at sea
      # level, full throttle and mixture 1 (tests/aircraft/test_propulsion.cpp).
      manifold_pressure_engine:
        displacement_in3: 320.0
        stroke_in: 4.375   # default
        compression_ratio: 8.5   # default
        volumetric_efficiency: 0.85   # default
        bsfc_lb_per_hp_h: 0.32
        max_manifold_pressure_inhg: 28.5   # maxmp
        min_manifold_pressure_inhg: 10.0   # minmp
        idle_rpm: 550
        peak_mean_piston_speed_fps: 100.0   # default
        static_fmep_pa: 46500.0   # default
        dynamic_fmep_pa_per_mps: 18400.0   # default
        static_friction_hp: 1.5   # default
        ram_air_factor: 1.0   # default
        mixture: 1.0   # full rich, as JSBSim sets it for a running engine
        mixture_efficiency:   # FGPiston's default MIXTURE table
          fuel_air_ratio: [0.05, 0.05137, 0.05179, 0.0543, 0.05842, 0.06312, 0.06942, 0.07786, 0.08845, 0.0927, 0.1012, 0.11455, 0.12158, 0.12435, 0.125]
          efficiency: [0.0, 0.00862, 0.21552, 0.48276, 0.7069, 0.83621, 0.93103, 1.0, 1.0, 0.98276, 0.93103, 0.72414, 0.4569, 0.23276, 0.0]
      thrust_line:   # JSBSim thruster location (-37.7, 0, 26.6) in, orient 0, 0, 0
        position_m: [0.95758, 0.00000, -0.67564]
        pitch_angle_deg: 0.0
        yaw_angle_deg: 0.0
      propeller:
        diameter_m: 1.9050   # 75 in
        inertia_kgm2: 2.2642   # ixx 1.67 slug ft^2
        sense: 1   # JSBSim sense 1: clockwise seen from the cockpit
        # C_THRUST and C_POWER of prop_75in2f.xml (the active tables); C_T at J = 2.4 is
        # interpolated between its 2.3 and 5.0 entries.
        advance_ratio: [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2, 2.1, 2.2, 2.3, 2.4, 5]
        thrust_coefficient: [0.073, 0.073, 0.072, 0.071, 0.069, 0.066, 0.062, 0.055, 0.045, 0.034, 0.024, 0.013, -0.006, -0.013, -0.024, -0.034, -0.045, -0.055, -0.062, -0.066, -0.069, -0.071, -0.072, -0.073, -0.073, -0.073]
        power_coefficient: [0.066, 0.07, 0.07, 0.066, 0.06, 0.053, 0.0501, 0.0469, 0.0426, 0.036, 0.0282, 0.0191, 0.0155, 0.0191, 0.0282, 0.036, 0.0426, 0.0469, 0.0501, 0.0516, 0.0525, 0.0525, 0.0522, 0.0511, 0.0504, 0.0493]
gear:
  slip_speed_mps: 0.002
  # The tyres' side force grows with the slip angle as JSBSim's default cornering curve
  # does near zero (landing_gear.hpp): 71 % of side_friction N at 5.95 deg.
  cornering_slip_deg: 5.95
  # JSBSim contacts: spring lbf/ft x 14.5939 -> N/m, damping lbf s/ft x 14.5939 -> N s/m.
  # BOGEY friction: static 0.8 (braking and side), rolling 0.02; STRUCTURE 0.2.
  contacts:
    - name: nose   # (-6.8, 0, -19.5) in
      position_m: [0.17272, 0.00000, 0.49530]
      spring_npm: 26269.0   # 1800 lbf/ft
      damping_nspm: 8756.3   # 600 lbf s/ft
      rolling_friction: 0.02
      braking_friction: 0.02
      side_friction: 0.8
      max_steer_deg: 10.0
      brake: none
    - name: left main   # (58.2, -43, -15.5) in
      position_m: [-1.47828, -1.09220, 0.39370]
      spring_npm: 78807.1   # 5400 lbf/ft
      damping_nspm: 23350.2   # 1600 lbf s/ft
      rolling_friction: 0.02
      braking_friction: 0.8
      side_friction: 0.8
      max_steer_deg: 0.0
      brake: left
    - name: right main   # (58.2, 43, -15.5) in
      position_m: [-1.47828, 1.09220, 0.39370]
      spring_npm: 78807.1   # 5400 lbf/ft
      damping_nspm: 23350.2   # 1600 lbf s/ft
      rolling_friction: 0.02
      braking_friction: 0.8
      side_friction: 0.8
      max_steer_deg: 0.0
      brake: right
    - name: nose skid   # structure (-37.7, 0, 26.6) in
      position_m: [0.95758, 0.00000, -0.67564]
      spring_npm: 291878.1   # 20000 lbf/ft
      damping_nspm: 29187.8   # 2000 lbf s/ft
      rolling_friction: 0.2
      braking_friction: 0.2
      side_friction: 0.2
      max_steer_deg: 0.0
      brake: none
    - name: tail skid   # structure (188, 0, 8) in
      position_m: [-4.77520, 0.00000, -0.20320]
      spring_npm: 291878.1   # 20000 lbf/ft
      damping_nspm: 29187.8   # 2000 lbf s/ft
      rolling_friction: 0.2
      braking_friction: 0.2
      side_friction: 0.2
      max_steer_deg: 0.0
      brake: none
    - name: left tip   # structure (43.2, -214.8, 59.4) in
      position_m: [-1.09728, -5.45592, -1.50876]
      spring_npm: 291878.1   # 20000 lbf/ft
      damping_nspm: 29187.8   # 2000 lbf s/ft
      rolling_friction: 0.2
      braking_friction: 0.2
      side_friction: 0.2
      max_steer_deg: 0.0
      brake: none
    - name: right tip   # structure (43.2, 214.8, 59.4) in
      position_m: [-1.09728, 5.45592, -1.50876]
      spring_npm: 291878.1   # 20000 lbf/ft
      damping_nspm: 29187.8   # 2000 lbf s/ft
      rolling_friction: 0.2
      braking_friction: 0.2
      side_friction: 0.2
      max_steer_deg: 0.0
      brake: none
controls:
  # JSBSim's aerosurface_scale limits, with no actuator dynamics on the primary surfaces.
  elevator: {max_deg: 23.0, min_deg: -28.0, time_constant_s: 0.0}   # +23 trailing edge down
  aileron: {max_deg: 20.0, min_deg: -15.0, time_constant_s: 0.0}    # right aileron down 20
  rudder: {max_deg: 16.0, time_constant_s: 0.0}
  flaps: {max_deg: 30.0, time_constant_s: 1.5}   # JSBSim traverses 0-30 deg in 4 s
  pitch_trim: {max_deg: 23.0}   # JSBSim adds the trim to the elevator command before its limit
