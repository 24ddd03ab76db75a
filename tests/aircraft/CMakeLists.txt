aw_add_test_suite(aircraft
  SOURCES test_wgs84.cpp
  DEPS aeroworks::aircraft)
