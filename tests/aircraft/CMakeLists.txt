aw_add_test_suite(aircraft
  SOURCES test_wgs84.cpp test_modes.cpp
  DEPS aeroworks::aircraft)
