# GPU player tests: need an X display (run ctest under xvfb-run -a -s "-screen 0 1600x1000x24").
set(FAMC_PLAYER_TEST_SOURCES
  bad_input_test.cpp capture_test.cpp gpu_reconstruction_test.cpp png_io_test.cpp
  stream_parts_test.cpp)
foreach(src ${FAMC_PLAYER_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE famc::player GTest::gtest GTest::gtest_main)
  famc_test_support(${name})
  add_dependencies(${name} famc-play famc_sample)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES FIXTURES_REQUIRED shared_data LABELS gui RESOURCE_LOCK display)
endforeach()
