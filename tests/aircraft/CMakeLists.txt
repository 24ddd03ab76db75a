aw_add_test_suite(aircraft
  SOURCES test_wgs84.cpp
          test_tables.cpp test_aerodynamics.cpp
  DEPS aeroworks::aircraft)
