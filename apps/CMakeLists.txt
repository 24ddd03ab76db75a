# The aeroworks executable: one source file per subcommand, registered in main.cpp.
add_executable(aeroworks main.cpp)
target_sources(aeroworks PRIVATE ik_command.cpp)
target_link_libraries(aeroworks PRIVATE
  aeroworks::aircraft aeroworks::cueing aeroworks::platform aeroworks::comms
  CLI11::CLI11 fmt::fmt)
target_include_directories(aeroworks PRIVATE "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/generated")
aw_target_warnings(aeroworks)

# aeroworks monitor: the DDS reference display.
target_sources(aeroworks PRIVATE monitor_command.cpp)
target_link_libraries(aeroworks PRIVATE aeroworks::comms_dds)
