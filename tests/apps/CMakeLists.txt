# Command-line tests run the real aeroworks executable.
add_test(NAME "apps: --version prints the project version"
  COMMAND aeroworks --version)
set_tests_properties("apps: --version prints the project version" PROPERTIES
  PASS_REGULAR_EXPRESSION "^aeroworks ${PROJECT_VERSION}")
add_test(NAME "apps: --help lists the program" COMMAND aeroworks --help)
set_tests_properties("apps: --help lists the program" PROPERTIES
  PASS_REGULAR_EXPRESSION "AeroWorks")

aw_add_test_suite(apps
  SOURCES test_scenario.cpp test_frame_pacer.cpp test_csv_log.cpp test_status_line.cpp test_motion_supervisor.cpp
  DEPS aeroworks::app)

# aeroworks trim, as a user runs it.
add_test(NAME "apps: trim of the F-16 at 502 ft/s converges and reports JSON"
  COMMAND aeroworks trim --aircraft data/aircraft/f16.yaml --airspeed 502ft/s --modes --format json
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim of the F-16 at 502 ft/s converges and reports JSON" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"converged\": true.*\"modes\": \\[.*\"name\": \"Dutch roll\"")
add_test(NAME "apps: trim below the stall speed fails and names the limit"
  COMMAND sh -c "\"$<TARGET_FILE:aeroworks>\" trim --aircraft data/aircraft/f16.yaml --airspeed 90ft/s 2>&1; echo exit=$?"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("apps: trim below the stall speed fails and names the limit" PROPERTIES
  PASS_REGULAR_EXPRESSION "throttle saturates at 1.0: 27.43 m/s is below the power-on stall speed.*exit=1")
