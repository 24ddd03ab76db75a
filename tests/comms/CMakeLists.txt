aw_add_test_suite(comms
  SOURCES
    test_joystick.cpp
    test_maestro.cpp
    test_maestro_link.cpp
    test_serial_port.cpp
  DEPS aeroworks::comms)
