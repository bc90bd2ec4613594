# Google Benchmark programs; run them from a Release build: build/release/bench/<name>.
function(wiresim_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
endfunction()

wiresim_bench(bench_solver SOURCES bench_solver.cc DEPS wiresim_solver)
