aw_add_library(cueing
  SOURCES digital_filter.cpp filter_cascade.cpp integrator.cpp filter_design.cpp
          washout_params.cpp classical_washout.cpp
          vestibular.cpp cue_scoring.cpp frequency_check.cpp cab_cue.cpp
  DEPS aeroworks::common aeroworks::platform Eigen3::Eigen)
