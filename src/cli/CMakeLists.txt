add_executable(wiresim
  command_verify.cc
  main.cc
)
target_include_directories(wiresim PRIVATE ${WIRESIM_SOURCE_ROOT})
target_compile_definitions(wiresim PRIVATE WIRESIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(wiresim PRIVATE wiresim_verify CLI11::CLI11)
# build/<type>/bin/wiresim: the path the README's commands use.
set_target_properties(wiresim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
