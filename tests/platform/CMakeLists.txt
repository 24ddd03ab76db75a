aw_add_test_suite(platform
  SOURCES test_pose.cpp
  DEPS aeroworks::platform)
