find_package(yaml-cpp REQUIRED)

wiresim_library(wiresim_job
  SOURCES
    cable_mesh.cc
    cable_section.cc
    diagnostics.cc
    joint_limits.cc
    links.cc
    load_job.cc
    parse_attachments.cc
    parse_bodies.cc
    parse_cable.cc
    parse_limits.cc
    parse_robot.cc
    parse_robot_bodies.cc
    parse_settings.cc
    parse_torsion.cc
    parse_trajectory.cc
    parse_urdf_robot.cc
    planned_motion.cc
    plausibility.cc
    suggest.cc
    units.cc
    yaml_guard.cc
    yaml_reader.cc
  DEPS wiresim_robot wiresim_contact yaml-cpp fmt::fmt)
