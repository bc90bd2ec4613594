wiresim_test(test_cli
  SOURCES
    cable_clearance_command_test.cc
    help_test.cc
    output_safety_test.cc
    compare_command_test.cc
    bad_input_test.cc
    render_command_test.cc
    render_without_job_test.cc
    run_command_test.cc
    sliding_command_test.cc
    sweep_command_test.cc
    sweep_fanout_test.cc
    optimize_command_test.cc
    verify_command_test.cc
  DEPS
    nlohmann_json::nlohmann_json
    yaml-cpp
    fmt::fmt
)
add_dependencies(test_cli wiresim)
target_compile_definitions(test_cli PRIVATE WIRESIM_EXE="$<TARGET_FILE:wiresim>")

# GCC 12 warns of a std::function member "maybe used uninitialized" inside libstdc++'s <regex>
# when this test is built -O2 with the sanitizers (a false positive in the library's own code).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(sweep_fanout_test.cc PROPERTIES COMPILE_OPTIONS
                              "-Wno-maybe-uninitialized")
endif()
