aw_add_library(comms
  SOURCES
    input_mapping.cpp
    joystick.cpp
    maestro.cpp
    maestro_link.cpp
    serial_port.cpp
  DEPS aeroworks::common CycloneDDS::ddsc SDL2::SDL2 Threads::Threads)

# DDS topics and their C++ wrappers: a library of its own (aeroworks::comms_dds).
add_subdirectory(dds)
