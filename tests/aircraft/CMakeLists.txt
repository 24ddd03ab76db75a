aw_add_test_suite(aircraft
  SOURCES test_wgs84.cpp test_modes.cpp test_newton_solver.cpp
  DEPS aeroworks::aircraft)
