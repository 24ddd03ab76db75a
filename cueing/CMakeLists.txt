aw_add_library(cueing
  SOURCES digital_filter.cpp
  DEPS aeroworks::common aeroworks::platform Eigen3::Eigen)
