aw_add_test_suite(aircraft
  SOURCES test_wgs84.cpp
          test_tables.cpp test_aerodynamics.cpp test_airframe.cpp test_propulsion.cpp
          test_controls.cpp test_landing_gear.cpp
  DEPS aeroworks::aircraft)
