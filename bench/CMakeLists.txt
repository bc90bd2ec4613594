# Google Benchmark programs; run them from a Release build: build/release/bench/<name>.
function(wiresim_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
endfunction()

wiresim_bench(bench_solver SOURCES bench_solver.cc DEPS wiresim_solver)
wiresim_bench(bench_pipeline SOURCES bench_pipeline.cc DEPS wiresim_sim wiresim_job wiresim_render)
target_compile_definitions(bench_pipeline PRIVATE WIRESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wiresim_bench(bench_torsion_element SOURCES bench_torsion_element.cc DEPS wiresim_beam)
wiresim_bench(bench_long_cable SOURCES bench_long_cable.cc DEPS wiresim_solver)
wiresim_bench(bench_cable_proximity SOURCES bench_cable_proximity.cc DEPS wiresim_sim wiresim_job)
