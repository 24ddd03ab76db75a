aw_add_library(common
  SOURCES yaml_reader.cpp units.cpp
  DEPS yaml-cpp::yaml-cpp)
