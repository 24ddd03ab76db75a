aw_add_library(comms
  SOURCES maestro.cpp
  DEPS aeroworks::common CycloneDDS::ddsc SDL2::SDL2 Threads::Threads)

# DDS topics and their C++ wrappers: a library of its own (aeroworks::comms_dds).
add_subdirectory(dds)
