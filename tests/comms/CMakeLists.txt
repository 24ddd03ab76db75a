aw_add_test_suite(comms
  SOURCES test_maestro.cpp
  DEPS aeroworks::comms)
