find_package(yaml-cpp REQUIRED)

wiresim_library(wiresim_sweep
  SOURCES
    fanout.cc
    key_path.cc
    merge.cc
    process_pool.cc
    scalar_type.cc
    search.cc
    sweep_input.cc
    sweep_result.cc
    variant_job.cc
    vary.cc
  DEPS
    wiresim_sim
    wiresim_job
    yaml-cpp
    nlohmann_json::nlohmann_json
    fmt::fmt
)
