# The fuzz targets: one libFuzzer entry point (LLVMFuzzerTestOneInput) per reader of outside
# input. With WIRESIM_FUZZ (clang) each becomes the libFuzzer program fuzz_<name>, run by
# tests/fuzz/run-fuzzers. Otherwise each is linked with a replay main as replay_<name> and
# registered in CTest over its seed corpus and its regressions, so that every finding stays a
# test of the ordinary suite and of the sanitizer build. pending/ holds findings whose fix is not
# in yet; only run-fuzzers replays those.
set(WIRESIM_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
if(WIRESIM_FUZZ)
  add_custom_target(fuzzers)
endif()

function(wiresim_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "DEPS;MORE_INPUTS" ${ARGN})
  if(WIRESIM_FUZZ)
    set(exe fuzz_${name})
    add_executable(${exe} fuzz_${name}.cc)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers ${exe})
  else()
    set(exe replay_${name})
    add_executable(${exe} fuzz_${name}.cc replay_main.cc)
    add_test(NAME fuzz_replay_${name}
      COMMAND ${exe} ${WIRESIM_FUZZ_DIR}/corpus/${name} ${WIRESIM_FUZZ_DIR}/regressions/${name}
              ${ARG_MORE_INPUTS}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
  target_link_libraries(${exe} PRIVATE ${ARG_DEPS})
  target_compile_definitions(${exe} PRIVATE WIRESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# The example jobs and the malformed cases of the job tests are seeds too, read where they lie.
wiresim_fuzz_target(job DEPS wiresim_sim wiresim_job
  MORE_INPUTS ${PROJECT_SOURCE_DIR}/configs ${PROJECT_SOURCE_DIR}/configs/benchmarks
              ${PROJECT_SOURCE_DIR}/tests/job/malformed)
wiresim_fuzz_target(csv_waypoints DEPS wiresim_robot)
wiresim_fuzz_target(stl DEPS wiresim_contact)
wiresim_fuzz_target(results DEPS wiresim_sim)
