aw_add_test_suite(aircraft
  SOURCES test_wgs84.cpp
          test_tables.cpp test_aerodynamics.cpp test_airframe.cpp test_propulsion.cpp
  DEPS aeroworks::aircraft)
