find_package(tinyxml2 REQUIRED)

wiresim_library(wiresim_robot
  SOURCES
    bounded_file.cc
    closest_name.cc
    csv_waypoints.cc
    dh_chain.cc
    kinematics.cc
    limit_violation.cc
    step_plan.cc
    trajectory.cc
    urdf_chain.cc
    urdf_error.cc
    urdf_reader.cc
    urdf_tree.cc
    xml_positions.cc
  DEPS wiresim_contact Eigen3::Eigen)
# tinyxml2 stays an implementation detail: no public header includes it.
target_link_libraries(wiresim_robot PRIVATE tinyxml2::tinyxml2)
