aw_add_library(platform
  SOURCES pose.cpp geometry.cpp head_frame.cpp inverse_kinematics.cpp jacobian.cpp
          feasibility.cpp forward_kinematics.cpp servo_pulse.cpp motion_limiter.cpp
          workspace.cpp
  DEPS aeroworks::common Eigen3::Eigen fmt::fmt)
