aw_add_library(comms
  SOURCES maestro.cpp
  DEPS aeroworks::common CycloneDDS::ddsc SDL2::SDL2 Threads::Threads)
