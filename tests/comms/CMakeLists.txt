aw_add_test_suite(comms
  SOURCES test_maestro.cpp
  DEPS aeroworks::comms)

# DDS: its own executable (label comms_dds, selected by `ctest -L comms` too).
add_subdirectory(dds)
