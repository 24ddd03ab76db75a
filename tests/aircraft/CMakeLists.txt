aw_add_test_suite(aircraft
  SOURCES
    test_wgs84.cpp test_geodetic.cpp test_earth_frames.cpp test_gravity.cpp
    test_attitude.cpp test_atmosphere.cpp
    test_aircraft_params.cpp test_turbulence.cpp test_simulation.cpp
    test_equations_of_motion.cpp
    test_tables.cpp test_aerodynamics.cpp test_airframe.cpp test_propulsion.cpp
    test_controls.cpp test_landing_gear.cpp test_flight.cpp
    test_modes.cpp test_modes_reduction.cpp test_newton_solver.cpp test_trim.cpp
    test_dense_lu.cpp test_serial_vector.cpp
  DEPS aeroworks::aircraft)
