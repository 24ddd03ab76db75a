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
