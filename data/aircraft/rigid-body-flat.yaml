# The same rigid body over a flat, non-rotating Earth with constant gravity, the frame of
# textbook validation cases.
name: rigid-body-flat
earth: {model: flat, gravity_mps2: 9.80665}
atmosphere: {model: stevens-lewis}
mass:
  mass_kg: 1000
  cg_m: [2.0, 0.0, 0.3]
  inertia:
    ixx_kgm2: 1200
    iyy_kgm2: 1800
    izz_kgm2: 2600
    ixy_kgm2: 30
    ixz_kgm2: 120
    iyz_kgm2: -20
pilot_head_m: [3.0, -0.3, -0.6]
integrator: {method: adams, rtol: 1.0e-8, atol: 1.0e-8}
