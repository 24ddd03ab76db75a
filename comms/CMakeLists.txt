aw_add_library(comms
  SOURCES
    maestro.cpp
    maestro_link.cpp
    serial_port.cpp
  DEPS aeroworks::common CycloneDDS::ddsc SDL2::SDL2 Threads::Threads)
