# Evektor SportStar (EV-97 family), the light-sport aircraft of the thesis's SimStar
# simulator. No aerodynamic data for it are published: every number below is an ESTIMATE
# from its geometry by standard textbook methods, written out so that it can be checked
# and replaced by measured data. Geometry from the type's public specifications: Rotax 912
# ULS 100 hp, 600 kg maximum take-off mass, rectangular wing of 8.6 m span and 1.23 m chord
# (S = 10.58 m^2, A = 7.0), split flaps, fixed tricycle gear.
#
# Methods (wing, then airplane):
#   lift slope, Helmbold/DATCOM: a_w = 2 pi A / (2 + sqrt(4 + A^2 / eta^2)), eta = 0.95
#                                 -> 4.56 /rad
#   downwash d(eps)/d(alpha) = 2 a_w / (pi A) = 0.42
#   tail (S_h = 2.0 m^2, l_t = 3.3 m, a_t = 3.5 /rad, eta_t = 0.9):
#     dCL_alpha = a_t (S_h/S) eta_t (1 - d eps/d alpha) = 0.35 -> CL_alpha = 4.91 /rad
#   zero-lift angle -3 deg (cambered 15 % section); CLmax clean 1.37 at 13 deg, then a stall
#   break (no published stall data: the shape follows typical light aircraft);
#   Oswald factor, Raymer: e = 1.78 (1 - 0.045 A^0.68) - 0.64 = 0.84 -> k = 1/(pi A e) = 0.054
#   CD0 = 0.028: equivalent skin friction 0.0055 x S_wet/S 4.5 plus 0.004 for fixed gear
#   -> (L/D)max = 1 / (2 sqrt(k CD0)) = 12.8
#   pitch: static margin 0.15 c -> Cm_alpha = -0.74 /rad; tail volume V_h = 0.51;
#     Cm_q = -2 a_t V_h eta_t l_t/c = -8.6, Cm_alpha_dot = Cm_q d eps/d alpha = -3.6,
#     elevator of about 40 % of the tail's chord: effectiveness tau = 0.6 (the thin-aerofoil
#     flap-effectiveness curve of DATCOM / Roskam VI at c_e/c_t = 0.4):
#     Cm_de = -a_t V_h eta_t tau = -0.96, CL_de = a_t (S_h/S) eta_t tau = 0.36;
#     Cm0 = -0.01 trims cruise (55 m/s) near -1 deg
#   split flaps (60 % span, 20 % chord): dCL 0.30 / 0.50, dCD 0.012 / 0.045, dCm -0.04 / -0.07
#     at 15 / 30 deg (DATCOM split-flap charts, approximate)
#   lateral-directional from a 1.0 m^2 fin at 3.5 m: CY_beta -0.36, Cn_beta 0.065, low-wing
#   dihedral effect Cl_beta -0.07; roll damping by strip theory with a finite-span correction
#   -0.50 (the C172P's -0.48 at A = 7.4); Cn_r -0.09, Cl_r 0.08, Cn_p -0.03
#   ground effect on induced drag, McCormick: phi = (16 h/b)^2 / (1 + (16 h/b)^2)
# Mass: radii of gyration of Roskam (Airplane Design V) for single-engine propeller aircraft,
# Rx 0.248, Ry 0.338, Rz 0.393: Ixx = m b^2 Rx^2 / 4, Iyy = m L^2 Ry^2 / 4,
# Izz = m ((b + L)/2)^2 Rz^2 / 4 (L = 5.98 m).
# Propeller (Woodcomp three-blade, 1.70 m): no published tables; the C_T(J), C_P(J) shape of
# the C172P's fixed-pitch propeller (JSBSim prop_75in2f) scaled by the solidity ratio 3/2,
# which gives a static speed near 1970 rpm (4800 engine rpm), as Rotax 912 installations show.
#
# Gear (Raymer 11.2, tricycle layout): the nose wheel carries 8-15 % of the weight and the
# mains stand behind the CG by at least the lift-off attitude (tip-back angle). Mains 0.26 m
# behind the CG, 1.05 m below it: nose-wheel share 0.26 / 1.60 = 16 %, tip-back angle
# atan(0.26 / 1.05) = 14 deg, above the 9 deg at which the tail skid touches. (Mains 0.41 m
# behind the CG, as first estimated, put 23 % on the nose wheel: the elevator could not lift
# it below 50 m/s, and the aircraft ran down the runway until the wing lifted it level.)
#
# Take-off and landing against the type's figures (ISA at 237 m, 600 kg): stall at CLmax
# 1.37 clean, 1.67 with 15 deg and 1.87 with 30 deg of flap gives 26.0, 23.6 and 22.3 m/s
# (51, 46 and 43 KCAS). The handbook's 39 KIAS clean and 32 KIAS with full flap read low by
# the pitot's position error at high alpha: as calibrated speeds at 600 kg they would need
# CLmax 2.3 and 3.4, beyond any plain wing with simple flaps. Rotation at 45-50 KIAS, a
# 55 KIAS lift-off at about 10 deg of pitch and a 62 KIAS flaps-30 approach (1.4 Vso) follow
# from these values; tests/apps/test_run.cpp flies the take-off.
#
# Reference frame: origin at the wing's root leading edge, x forward, y right, z down.
name: Evektor SportStar (estimated)
earth:
  model: wgs84
atmosphere:
  model: isa
mass:
  mass_kg: 600.0
  cg_m: [-0.344, 0.0, 0.0]   # 0.28 c behind the leading edge, at the wing's height + 0.15 m
  inertia:
    ixx_kgm2: 682.0
    iyy_kgm2: 613.0
    izz_kgm2: 1231.0
    ixz_kgm2: 0.0
# The gear's springs and friction make the equations stiff on the ground: BDF with Newton
# while the gear may reach it, Adams (no Newton matrix) in the air ('auto').
# Tolerances for motion cueing: a step may err by 1e-5 of a state plus 1e-4 absolute (the
# position by 1e-4 m alone), e.g. 3e-4 m/s at 30 m/s and 1e-4 rad/s (0.006 deg/s) of body
# rate, against the 3 deg/s of the rotation-perception threshold
# (data/washout/classical.yaml) and the millimetres the platform resolves. Against 1e-6
# they save a quarter of the take-off's steps and half the landing's (bench_simulator:
# 1901 against 2650, 3062 against 5265).
integrator: {method: auto, rtol: 1.0e-5, atol: 1.0e-4}
pilot_head_m: [-0.30, -0.30, -0.75]   # left seat, about at the CG, 0.75 m above it
reference:
  wing_area_m2: 10.578
  span_m: 8.6
  chord_m: 1.23
  aero_reference_m: [-0.3075, 0.0, 0.15]   # quarter chord of the low wing
  mac_leading_edge_m: [0.0, 0.0, 0.15]   # a quarter chord ahead of the reference point
aerodynamics:
  force_axes: wind
  moment_axes: body
  # alpha-dot from a first-order filter of alpha. Its pole, -1/tau, is the equations'
  # fastest: at 0.02 s (-50/s) it held Adams below one step a 25 ms frame (cruise: 1.55
  # steps a frame; one at 0.03 s). Against the true alpha-dot (tau -> 0) the short period
  # at 40 m/s (aeroworks trim --modes: wn 3.90 rad/s, zeta 0.726) moves by +1.3 % / +1.1 %
  # at 0.02 s and +2.0 % / +1.7 % at 0.03 s, far inside this estimate's uncertainty.
  alpha_dot_time_constant_s: 0.03
  coefficients:
    CD:
      - name: CD0
        factors:
          - {constant: 0.028}
      - name: CD_flaps
        factors:
          - table:
              axes:
                - {variable: flaps_deg, breakpoints: [0, 15, 30]}
              values: [0.0, 0.012, 0.045]
      # Induced drag k (CL_wb + dCL_flaps)^2 phi(h/b), written out as three products.
      - name: CDi_clean
        factors:
          - {constant: 0.054}
          - &cl_clean
            table:
              axes:
                - {variable: alpha_deg, breakpoints: [-10, -5, 0, 5, 10, 13, 15, 18, 22, 30]}
              values: [-0.600, -0.171, 0.257, 0.686, 1.114, 1.372, 1.33, 1.15, 1.0, 0.95]
          - *cl_clean
          - &ground_effect
            table:
              axes:
                - {variable: height_agl_over_span, breakpoints: [0, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0, 3.0]}
              values: [0.0, 0.390, 0.719, 0.911, 0.958, 0.985, 0.996, 1.0]
      - name: CDi_cross
        factors:
          - {constant: 0.108}
          - *cl_clean
          - &cl_flaps
            table:
              axes:
                - {variable: flaps_deg, breakpoints: [0, 15, 30]}
              values: [0.0, 0.30, 0.50]
          - *ground_effect
      - name: CDi_flaps
        factors:
          - {constant: 0.054}
          - *cl_flaps
          - *cl_flaps
          - *ground_effect
      # Separated flow past the stall, beyond what k CL^2 gives (flat-plate-like growth).
      - name: CD_stall
        factors:
          - table:
              axes:
                - {variable: alpha_deg, breakpoints: [13, 18, 30]}
              values: [0.0, 0.08, 0.35]
      - name: CD_beta
        factors:
          - {constant: 0.15}
          - {abs: beta_rad}
    CY:
      - name: CY_beta
        factors:
          - {constant: -0.36}
          - {variable: beta_rad}
      - name: CY_dr
        factors:
          - {constant: 0.15}
          - {variable: rudder_rad}
      - name: CY_r
        factors:
          - {constant: 0.20}
          - {variable: r_hat}
    CL:
      - name: CL_wb
        factors:
          - *cl_clean
      - name: CL_flaps
        factors:
          - *cl_flaps
      - name: CL_de
        factors:
          - {constant: 0.36}
          - {variable: elevator_rad}
      - name: CL_q
        factors:
          - {constant: 3.2}   # 2 a_t V_h eta_t
          - {variable: q_hat}
      - name: CL_alpha_dot
        factors:
          - {constant: 1.3}   # CL_q d eps / d alpha
          - {variable: alpha_dot_hat}
    Cl:
      - name: Cl_beta
        factors:
          - {constant: -0.07}
          - {variable: beta_rad}
      - name: Cl_p
        factors:
          - {constant: -0.50}
          - {variable: p_hat}
      - name: Cl_r
        factors:
          - {constant: 0.08}
          - {variable: r_hat}
      - name: Cl_da   # positive aileron (right aileron down) rolls left
        factors:
          - {constant: -0.15}
          - {variable: aileron_rad}
      - name: Cl_dr
        factors:
          - {constant: 0.01}
          - {variable: rudder_rad}
    Cm:
      - name: Cm0
        factors:
          - {constant: -0.01}
      - name: Cm_alpha
        factors:
          - {constant: -0.74}
          - {variable: alpha_rad}
      - name: Cm_q
        factors:
          - {constant: -8.6}
          - {variable: q_hat}
      - name: Cm_alpha_dot
        factors:
          - {constant: -3.6}
          - {variable: alpha_dot_hat}
      - name: Cm_de
        factors:
          - {constant: -0.96}
          - {variable: elevator_rad}
      - name: Cm_flaps
        factors:
          - table:
              axes:
                - {variable: flaps_deg, breakpoints: [0, 15, 30]}
              values: [0.0, -0.04, -0.07]
    Cn:
      - name: Cn_beta
        factors:
          - {constant: 0.065}
          - {variable: beta_rad}
      - name: Cn_p
        factors:
          - {constant: -0.03}
          - {variable: p_hat}
      - name: Cn_r
        factors:
          - {constant: -0.09}
          - {variable: r_hat}
      - name: Cn_da   # adverse yaw: the lowered right aileron drags the right wing back
        factors:
          - {constant: 0.01}
          - {variable: aileron_rad}
      - name: Cn_dr
        factors:
          - {constant: -0.06}
          - {variable: rudder_rad}
propulsion:
  engines:
    - name: Rotax 912 ULS with three-blade fixed-pitch propeller
      type: piston
      max_power_w: 73500.0   # 100 hp at 5800 engine rpm
      rated_rpm: 2387        # propeller rpm: 5800 / 2.43 (reduction gearbox)
      min_throttle: 0.08
      thrust_line:
        position_m: [1.90, 0.0, 0.05]
        pitch_angle_deg: 0.0
        yaw_angle_deg: 0.0
      propeller:
        diameter_m: 1.70
        inertia_kgm2: 0.60   # three wooden blades and hub, with the gearbox's share
        sense: 1
        advance_ratio: [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2, 2.1, 2.2, 2.3, 2.4, 5]
        # 1.5 x prop_75in2f C_THRUST and C_POWER
        thrust_coefficient: [0.1095, 0.1095, 0.108, 0.1065, 0.1035, 0.099, 0.093, 0.0825, 0.0675, 0.051, 0.036, 0.0195, -0.009, -0.0195, -0.036, -0.051, -0.0675, -0.0825, -0.093, -0.099, -0.1035, -0.1065, -0.108, -0.1095, -0.1095, -0.1095]
        power_coefficient: [0.099, 0.105, 0.105, 0.099, 0.09, 0.0795, 0.07515, 0.07035, 0.0639, 0.054, 0.0423, 0.02865, 0.02325, 0.02865, 0.0423, 0.054, 0.0639, 0.07035, 0.07515, 0.0774, 0.07875, 0.07875, 0.0783, 0.07665, 0.0756, 0.07395]
gear:
  slip_speed_mps: 0.002
  # The tyres' side force grows with the slip angle as JSBSim's default cornering curve
  # does near zero (landing_gear.hpp): 71 % of side_friction N at 5.95 deg.
  cornering_slip_deg: 5.95
  # Static deflection about 5 cm; damping ratio about 0.5 on each wheel's share of the mass
  # (nose 16 %, each main 42 %: k = share g / 0.05 m, c = 2 0.5 sqrt(k share)).
  contacts:
    - {name: nose, position_m: [1.00, 0.0, 1.05], spring_npm: 19000.0, damping_nspm: 1350.0,
       rolling_friction: 0.03, braking_friction: 0.03, side_friction: 0.8, max_steer_deg: 12.0,
       brake: none}
    - {name: left main, position_m: [-0.60, -0.90, 1.05], spring_npm: 49000.0,
       damping_nspm: 3520.0, rolling_friction: 0.03, braking_friction: 0.7, side_friction: 0.8,
       max_steer_deg: 0.0, brake: left}
    - {name: right main, position_m: [-0.60, 0.90, 1.05], spring_npm: 49000.0,
       damping_nspm: 3520.0, rolling_friction: 0.03, braking_friction: 0.7, side_friction: 0.8,
       max_steer_deg: 0.0, brake: right}
    - {name: tail skid, position_m: [-4.4, 0.0, 0.45], spring_npm: 200000.0,
       damping_nspm: 20000.0, rolling_friction: 0.3, braking_friction: 0.3, side_friction: 0.3,
       max_steer_deg: 0.0, brake: none}
    - {name: left tip, position_m: [-0.6, -4.3, 0.10], spring_npm: 200000.0,
       damping_nspm: 20000.0, rolling_friction: 0.3, braking_friction: 0.3, side_friction: 0.3,
       max_steer_deg: 0.0, brake: none}
    - {name: right tip, position_m: [-0.6, 4.3, 0.10], spring_npm: 200000.0,
       damping_nspm: 20000.0, rolling_friction: 0.3, braking_friction: 0.3, side_friction: 0.3,
       max_steer_deg: 0.0, brake: none}
controls:
  elevator: {max_deg: 25.0, time_constant_s: 0.0}
  aileron: {max_deg: 20.0, time_constant_s: 0.0}
  rudder: {max_deg: 25.0, time_constant_s: 0.0}
  flaps: {max_deg: 30.0, time_constant_s: 1.5}
  pitch_trim: {max_deg: 10.0}
