wiresim_test(test_job
  SOURCES
    attachment_kinds_test.cc
    sliding_attachments_test.cc
    bodies_test.cc
    bounds_test.cc
    cable_mesh_test.cc
    cable_test.cc
    configs_test.cc
    diagnostics_test.cc
    files_test.cc
    keys_and_types_test.cc
    render_keys_test.cc
    motion_test.cc
    planned_motion_test.cc
    plausibility_test.cc
    robot_bodies_test.cc
    robot_test.cc
    torsion_test.cc
    twist_limits_test.cc
    contact_tolerance_test.cc
    units_test.cc
    urdf_job_test.cc
    yaml_reader_test.cc
    yaml_guard_test.cc
  DEPS wiresim_job)

# The JSON Schema against every example job (must pass) and tests/job/malformed (must fail).
# Debian's interpreter, since python3-jsonschema and python3-yaml are Debian packages.
add_test(NAME job_schema
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
