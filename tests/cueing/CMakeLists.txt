aw_add_test_suite(cueing
  SOURCES test_digital_filter.cpp
  DEPS aeroworks::cueing)
