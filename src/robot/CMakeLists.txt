wiresim_library(wiresim_robot
  SOURCES
    csv_waypoints.cc
    dh_chain.cc
    kinematics.cc
    limit_violation.cc
    step_plan.cc
    trajectory.cc
  DEPS Eigen3::Eigen)
