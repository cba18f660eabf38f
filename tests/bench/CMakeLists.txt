find_package(benchmark REQUIRED)
# Each tests/bench/bench_*.cpp is a Google Benchmark executable (not run by CTest by default;
# the smoke tests below run each one briefly so that CI keeps them working).
file(GLOB FAMC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
list(FILTER FAMC_BENCH_SOURCES EXCLUDE REGEX "bench_improvements\\.cpp$")  # plain main, below
foreach(src ${FAMC_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE famc::codec benchmark::benchmark)
  famc_test_defines(${name})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/codec/src)
  add_test(NAME bench_smoke.${name} COMMAND ${name} --benchmark_min_time=0.01)
  set_tests_properties(bench_smoke.${name} PROPERTIES LABELS "bench;slow" FIXTURES_REQUIRED shared_data)
endforeach()

# bench_improvements: a plain program (RD sweeps, writes CSV + Markdown); the smoke test runs it
# on the bundled sample with a tiny grid.
add_executable(bench_improvements ${CMAKE_CURRENT_SOURCE_DIR}/bench_improvements.cpp)
target_link_libraries(bench_improvements PRIVATE famc::codec)
famc_test_defines(bench_improvements)
add_dependencies(bench_improvements famc_sample)
add_test(NAME bench_smoke.bench_improvements
         COMMAND bench_improvements --smoke --md ${CMAKE_CURRENT_BINARY_DIR}/improvements_smoke.md
                 --csv ${CMAKE_CURRENT_BINARY_DIR}/improvements_smoke.csv)
set_tests_properties(bench_smoke.bench_improvements PROPERTIES LABELS "bench;slow" TIMEOUT 120)
