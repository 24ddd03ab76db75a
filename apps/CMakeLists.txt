# The application layer: everything that touches a clock, a file or a device on behalf of
# the user. aeroworks_app holds the pieces the subcommands share, so tests can link them.
aw_add_library(app
  SOURCES
    scenario.cpp frame_pacer.cpp csv_log.cpp plots.cpp signals.cpp status_line.cpp out_folder.cpp
    motion_supervisor.cpp simulator.cpp run_log.cpp dds_publish.cpp input_sources.cpp
    realtime.cpp monitor_line.cpp
  DEPS aeroworks::aircraft aeroworks::cueing aeroworks::platform aeroworks::comms
       aeroworks::comms_dds fmt::fmt)

# The aeroworks executable: one source file per subcommand, registered in main.cpp.
add_executable(aeroworks main.cpp)
target_sources(aeroworks PRIVATE run_command.cpp)
target_sources(aeroworks PRIVATE trim_command.cpp)
target_sources(aeroworks PRIVATE ik_command.cpp)
target_sources(aeroworks PRIVATE monitor_command.cpp)  # the DDS reference display
target_link_libraries(aeroworks PRIVATE aeroworks::app CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json)
aw_target_warnings(aeroworks)
