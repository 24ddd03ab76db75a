aw_add_library(platform
  SOURCES pose.cpp
  DEPS aeroworks::common Eigen3::Eigen)
