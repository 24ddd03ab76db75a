aw_add_test_suite(common
  SOURCES test_units.cpp test_yaml_reader.cpp
  DEPS aeroworks::common)
