wiresim_library(wiresim_robot
  SOURCES
    csv_waypoints.cc
    dh_chain.cc
    limit_violation.cc
    step_plan.cc
    trajectory.cc
  DEPS wiresim_contact Eigen3::Eigen)
