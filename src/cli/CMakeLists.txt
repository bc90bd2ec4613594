add_executable(wiresim
  command_compare.cc
  command_export.cc
  command_optimize.cc
  command_render.cc
  command_validate.cc
  command_run.cc
  command_sweep.cc
  command_verify.cc
  help.cc
  main.cc
  progress.cc
  run_results.cc
)
target_include_directories(wiresim PRIVATE ${WIRESIM_SOURCE_ROOT})
target_compile_definitions(wiresim PRIVATE WIRESIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(wiresim PRIVATE wiresim_verify wiresim_sim wiresim_job wiresim_render wiresim_reports wiresim_sweep CLI11::CLI11
                                      fmt::fmt)
# build/<type>/bin/wiresim: the path the README's commands use.
set_target_properties(wiresim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
