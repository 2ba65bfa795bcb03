# Google Benchmark programs, one per question; results in docs/benchmarks.md.
# umbra_add_benchmark(NAME [SOURCES ...]): NAME.cc plus extra sources, linked to umbra::core.
function(umbra_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_executable(${name} ${name}.cc ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE umbra::core benchmark::benchmark)
endfunction()

umbra_add_benchmark(bench_cell_integrals)
umbra_add_benchmark(bench_evaluate)
# The grid comparison measures error against the tests' independent quadrature.
umbra_add_benchmark(bench_grid_vs_exact
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/../tests/core/reference_quadrature.cc)
target_include_directories(bench_grid_vs_exact PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../tests/core)
umbra_add_benchmark(bench_simulate_step)
# The C++ side of the Python package's overhead (bench/python_overhead.py).
umbra_add_benchmark(bench_evaluate_team)
target_link_libraries(bench_evaluate_team PRIVATE umbra::report)
