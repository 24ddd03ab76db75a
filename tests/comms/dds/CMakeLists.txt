# The peer process the two-process tests start.
add_executable(aw_dds_peer peer.cpp)
target_link_libraries(aw_dds_peer PRIVATE aeroworks::comms_dds CLI11::CLI11)
target_include_directories(aw_dds_peer PRIVATE "${PROJECT_SOURCE_DIR}")
aw_target_warnings(aw_dds_peer)

aw_add_test_suite(comms_dds
  SOURCES test_input_validation.cpp test_endpoints.cpp test_two_processes.cpp test_monitor.cpp
          test_lan_namespaces.cpp test_security.cpp
  DEPS aeroworks::comms_dds)
add_dependencies(test_comms_dds aw_dds_peer aeroworks)
