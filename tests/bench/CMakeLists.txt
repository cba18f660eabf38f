find_package(benchmark REQUIRED)
# Each tests/bench/bench_*.cpp is a Google Benchmark executable (not run by CTest by default;
# the smoke tests below run each one briefly so that CI keeps them working).
# (bench_improvements: plain main; bench_playback: Qt program; both below.)
set(FAMC_BENCH_SOURCES
  bench_codec.cpp bench_entropy.cpp bench_metrics.cpp bench_segmentation.cpp)
foreach(src ${FAMC_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE famc::codec benchmark::benchmark)
  famc_test_support(${name})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/codec/src)
  add_test(NAME bench_smoke.${name} COMMAND ${name} --benchmark_min_time=0.01)
  set_tests_properties(bench_smoke.${name} PROPERTIES LABELS "bench;slow" FIXTURES_REQUIRED shared_data)
endforeach()

# bench_improvements: a plain program (RD sweeps, writes CSV + Markdown); the smoke test runs it
# on the bundled sample with a tiny grid.
add_executable(bench_improvements ${CMAKE_CURRENT_SOURCE_DIR}/bench_improvements.cpp
                                  ${CMAKE_CURRENT_SOURCE_DIR}/improvements_support.cpp)
target_link_libraries(bench_improvements PRIVATE famc::codec)
famc_test_support(bench_improvements)
add_dependencies(bench_improvements famc_sample)
add_test(NAME bench_smoke.bench_improvements
         COMMAND bench_improvements --smoke --md ${CMAKE_CURRENT_BINARY_DIR}/improvements_smoke.md
                 --csv ${CMAKE_CURRENT_BINARY_DIR}/improvements_smoke.csv)
set_tests_properties(bench_smoke.bench_improvements PROPERTIES LABELS "bench;slow" TIMEOUT 120)

# bench_keyframe: a plain program (key-frame chunk parts against Draco's own size, issue 18).
add_executable(bench_keyframe ${CMAKE_CURRENT_SOURCE_DIR}/bench_keyframe.cpp)
target_link_libraries(bench_keyframe PRIVATE famc::codec)
target_include_directories(bench_keyframe PRIVATE ${CMAKE_SOURCE_DIR}/codec/src)

# bench_scaling: seconds and peak memory per vertex-frame of famc encode/decode (child processes)
# on cow and refined samples; the smoke test runs the bundled sample and a 3000 x 40 sample.
find_package(nlohmann_json REQUIRED)
add_executable(bench_scaling ${CMAKE_CURRENT_SOURCE_DIR}/bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE nlohmann_json::nlohmann_json)
famc_test_support(bench_scaling)
add_dependencies(bench_scaling famc famc-make-sample famc_sample)
add_test(NAME bench_smoke.bench_scaling COMMAND bench_scaling --smoke)
set_tests_properties(bench_smoke.bench_scaling PROPERTIES LABELS bench TIMEOUT 300)

# paper_table1: a famc rd/compare front's KG at the paper's Table 1 rates (adjusted FAMC).
add_executable(paper_table1 ${CMAKE_CURRENT_SOURCE_DIR}/paper_table1.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/improvements_support.cpp)
target_link_libraries(paper_table1 PRIVATE famc::codec nlohmann_json::nlohmann_json)
add_test(NAME bench_smoke.paper_table1_rejects_unknown_sequence
         COMMAND paper_table1 horse ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
set_tests_properties(bench_smoke.paper_table1_rejects_unknown_sequence PROPERTIES
                     LABELS "bench" PASS_REGULAR_EXPRESSION "no Table 1 data for 'horse'")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/paper_table1_front.json
     "{\"front\": [{\"bpfv_no_key\": 0.2, \"kg\": 1.0}, {\"bpfv_no_key\": 3.0, \"kg\": 0.02}]}")
add_test(NAME bench_smoke.paper_table1_dance
         COMMAND paper_table1 dance ${CMAKE_CURRENT_BINARY_DIR}/paper_table1_front.json)
# At 0.25 bpfv the line from (0.2, 1.0) to (3.0, 0.02) is at 0.9825, the paper's 1.31: 0.750.
set_tests_properties(bench_smoke.paper_table1_dance PROPERTIES LABELS "bench"
                     PASS_REGULAR_EXPRESSION "0\\.25 +1\\.31 +0\\.9825 +0\\.750")

# famc-bench: FAMC against Draco, meshoptimizer and zstd (tests/bench/famc_bench, README).
find_package(meshoptimizer REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
add_library(famc_bench_adapters STATIC
  famc_bench/bench_point.cpp famc_bench/decode_race.cpp famc_bench/draco_adapter.cpp
  famc_bench/draco_codec.cpp famc_bench/famc_adapter.cpp famc_bench/grid_quantizer.cpp
  famc_bench/meshopt_adapter.cpp famc_bench/report.cpp famc_bench/zstd_adapter.cpp)
target_link_libraries(famc_bench_adapters PUBLIC famc::codec draco::draco
                                          meshoptimizer::meshoptimizer PkgConfig::ZSTD)
add_executable(famc-bench ${CMAKE_CURRENT_SOURCE_DIR}/famc_bench/main.cpp)
find_package(CLI11 REQUIRED)
target_link_libraries(famc-bench PRIVATE famc_bench_adapters CLI11::CLI11)
target_include_directories(famc-bench PRIVATE ${CMAKE_SOURCE_DIR}/app/common)
famc_test_support(famc-bench)
add_dependencies(famc-bench famc_sample)
add_test(NAME bench_smoke.famc-bench
         COMMAND famc-bench --sequences sample --quick --out ${CMAKE_CURRENT_BINARY_DIR}/famc-bench-smoke)
set_tests_properties(bench_smoke.famc-bench PROPERTIES LABELS bench TIMEOUT 120)
add_executable(famc_bench_test ${CMAKE_CURRENT_SOURCE_DIR}/famc_bench/tests/famc_bench_test.cpp)
target_link_libraries(famc_bench_test PRIVATE famc_bench_adapters GTest::gtest GTest::gtest_main)
target_include_directories(famc_bench_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/famc_bench)
famc_test_support(famc_bench_test)
gtest_discover_tests(famc_bench_test DISCOVERY_TIMEOUT 60
                     PROPERTIES FIXTURES_REQUIRED shared_data LABELS bench)

# bench_playback: playback frame rate of two AnimationViews (Qt program, needs X: xvfb-run). The
# smoke test plays the bundled sample once.
if(FAMC_BUILD_GUI)
  find_package(nlohmann_json REQUIRED)
  add_executable(bench_playback ${CMAKE_CURRENT_SOURCE_DIR}/bench_playback.cpp)
  target_link_libraries(bench_playback PRIVATE famc::widgets nlohmann_json::nlohmann_json)
  famc_test_support(bench_playback)
  add_dependencies(bench_playback famc_sample)
  add_test(NAME bench_smoke.bench_playback
           COMMAND bench_playback ${CMAKE_BINARY_DIR}/sample/sample.pc2 --passes 1 --overlay)
  set_tests_properties(bench_smoke.bench_playback PROPERTIES LABELS "bench;gui" TIMEOUT 120
                       RESOURCE_LOCK display RUN_SERIAL TRUE)
endif()
