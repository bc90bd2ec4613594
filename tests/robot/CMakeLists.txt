# yaml-cpp reads the jobs' robot blocks in urdf_robots_test (job_dh_chain.h), below the job room.
find_package(yaml-cpp REQUIRED)

wiresim_test(test_robot
  SOURCES
    csv_waypoints_test.cc
    dh_chain_test.cc
    kinematics_test.cc
    kr120_test.cc
    step_plan_test.cc
    trajectory_test.cc
    ur10e_test.cc
    urdf_chain_test.cc
    urdf_reader_test.cc
    urdf_robots_test.cc
  DEPS wiresim_robot yaml-cpp)
