find_package(yaml-cpp REQUIRED)

wiresim_library(wiresim_sweep
  SOURCES
    key_path.cc
    process_pool.cc
    scalar_type.cc
    sweep_result.cc
    variant_job.cc
    vary.cc
  DEPS
    wiresim_job
    yaml-cpp
    nlohmann_json::nlohmann_json
    fmt::fmt
)
