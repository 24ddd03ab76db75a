aw_add_test_suite(platform
  SOURCES test_pose.cpp test_geometry.cpp test_inverse_kinematics.cpp test_jacobian.cpp
          test_forward_kinematics.cpp test_feasibility.cpp test_motion_limiter.cpp
          test_servo_pulse.cpp test_workspace.cpp test_head_frame.cpp
  DEPS aeroworks::platform)
