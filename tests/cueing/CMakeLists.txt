aw_add_test_suite(cueing
  SOURCES test_digital_filter.cpp test_filter_cascade.cpp test_integrator.cpp
          test_filter_design.cpp
  DEPS aeroworks::cueing)
