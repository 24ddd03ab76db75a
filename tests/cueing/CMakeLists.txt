aw_add_test_suite(cueing
  SOURCES test_digital_filter.cpp test_filter_cascade.cpp test_integrator.cpp
          test_filter_design.cpp test_classical_washout.cpp
          test_washout_params.cpp test_washout_files.cpp
          test_vestibular.cpp test_cue_scoring.cpp
          test_frequency_check.cpp test_cab_cue.cpp
  DEPS aeroworks::cueing)
