aw_add_test_suite(comms
  SOURCES
    test_joystick.cpp
    test_maestro.cpp
    test_maestro_link.cpp
    test_serial_port.cpp
  DEPS aeroworks::comms)

# DDS: its own executable (label comms_dds, selected by `ctest -L comms` too).
add_subdirectory(dds)
