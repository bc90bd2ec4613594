find_package(Threads REQUIRED)

wiresim_library(wiresim_sim
  SOURCES
    attachment_clearance.cc
    bodies.cc
    cable_run.cc
    job_json.cc
    json_writer.cc
    motion.cc
    output_dir.cc
    output_error.cc
    output_marker.cc
    results_json.cc
    results_match.cc
    results_read.cc
    run.cc
    step_finiteness.cc
    step_metrics.cc
  DEPS
    wiresim_job
    wiresim_solver
    wiresim_robot
    wiresim_contact
    nlohmann_json::nlohmann_json
    fmt::fmt
    Threads::Threads
)
