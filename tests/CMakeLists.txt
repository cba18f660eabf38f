find_package(GTest REQUIRED)
include(GoogleTest)

set(FAMC_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(FAMC_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "The shared test data")

# Fixture: unpack the big shared sequences into the build tree once (skips when absent).
add_test(NAME unpack_shared_data
         COMMAND bash ${CMAKE_SOURCE_DIR}/cmake/unpack-shared-data.sh ${FAMC_SHARED_DATA_DIR}
                 ${CMAKE_BINARY_DIR}/data)
set_tests_properties(unpack_shared_data PROPERTIES FIXTURES_SETUP shared_data TIMEOUT 900)

# CI check: nothing under codec/ includes Qt or VTK.
add_test(NAME codec_has_no_gui_deps
         COMMAND ${CMAKE_COMMAND} -DCODEC_DIR=${CMAKE_SOURCE_DIR}/codec
                 -P ${CMAKE_SOURCE_DIR}/cmake/CheckCodecDeps.cmake)

# The build's paths (executables, fixtures, shared data) reach the tests through one generated
# source (support/test_paths.h), not -D definitions: objects that hold no absolute path hit the
# compiler cache from a clone in any folder. The source is written at the end of this file, once
# every executable target exists.
add_library(famc_test_paths STATIC ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp PROPERTIES GENERATED TRUE)
target_include_directories(famc_test_paths PUBLIC ${FAMC_TESTS_DIR}/support)

# The tests' support headers and this build's paths (support/test_paths.h) for `target`.
function(famc_test_support target)
  target_link_libraries(${target} PRIVATE famc_test_paths)
endfunction()

# Codec unit tests: each tests/codec/NAME_test.cpp is its own executable (a broken file stays local).
set(FAMC_CODEC_TEST_SOURCES
  codec/atomic_write_test.cpp codec/binarization_test.cpp codec/byte_io_test.cpp
  codec/cabac_test.cpp codec/cluster_graph_test.cpp codec/cluster_stats_test.cpp
  codec/codec_roundtrip_test.cpp codec/container_test.cpp codec/corruption_sweep_test.cpp
  codec/decoder_crafted_test.cpp codec/decoder_stream_test.cpp
  codec/encoder_cache_test.cpp codec/encoder_stages_test.cpp codec/file_util_test.cpp
  codec/golden_stream_test.cpp codec/improvements_test.cpp codec/io_folder_test.cpp
  codec/io_gltf_animation_test.cpp codec/io_gltf_malformed_test.cpp codec/io_gltf_read_test.cpp
  codec/io_gltf_shared_test.cpp codec/io_gltf_write_test.cpp
  codec/io_natural_sort_test.cpp codec/io_obj_test.cpp codec/io_off_test.cpp
  codec/io_ply_test.cpp codec/io_pointcache_test.cpp codec/io_shared_data_test.cpp
  codec/io_write_test.cpp codec/io_wrl_test.cpp codec/keyframe_codec_test.cpp
  codec/keyframe_malformed_test.cpp codec/keyframe_order_test.cpp
  codec/keyframe_vertex_order_test.cpp codec/keyframe_leftovers_test.cpp
  codec/ld_layers_test.cpp codec/ld_predictors_test.cpp codec/lifting_test.cpp
  codec/limits_test.cpp codec/metrics_dance_test.cpp codec/metrics_diameter_test.cpp
  codec/metrics_kg_test.cpp codec/metrics_mesh_edges_test.cpp codec/metrics_sted_test.cpp
  codec/option_table_test.cpp codec/rate_control_test.cpp codec/rd_curve_test.cpp codec/regressions_test.cpp
  codec/residual_modes_test.cpp codec/residual_pipeline_test.cpp
  codec/roundtrip_shared_test.cpp codec/segmentation_test.cpp codec/stream_header_test.cpp codec/test_data_policy_test.cpp
  codec/vertex_order_test.cpp codec/virtual_edges_test.cpp)
foreach(src ${FAMC_CODEC_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE famc::codec GTest::gtest GTest::gtest_main Eigen3::Eigen
                                        nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/codec/src)
  famc_test_support(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES FIXTURES_REQUIRED shared_data LABELS codec)
endforeach()
# Tests that bound the decoder's memory count the heap (support/heap_counter.cpp replaces new).
foreach(name corruption_sweep_test decoder_crafted_test)
  target_sources(${name} PRIVATE ${FAMC_TESTS_DIR}/support/heap_counter.cpp)
endforeach()

# CLI tests (run the famc executable): tests/cli/*_test.cpp.
set(FAMC_CLI_TEST_SOURCES
  cli/codec_cli_test.cpp cli/compare_test.cpp cli/eval_test.cpp cli/gltf_cli_test.cpp
  cli/info_test.cpp cli/params_test.cpp)
find_package(nlohmann_json REQUIRED)
foreach(src ${FAMC_CLI_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE famc::codec GTest::gtest GTest::gtest_main
                                        nlohmann_json::nlohmann_json)
  famc_test_support(${name})
  add_dependencies(${name} famc famc_sample)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES FIXTURES_REQUIRED shared_data LABELS cli)
endforeach()

# docs/options.md is generated from the option table (`famc options --markdown`).
add_test(NAME docs_options_up_to_date
         COMMAND ${CMAKE_COMMAND} -DFAMC=$<TARGET_FILE:famc> -DDOC=${CMAKE_SOURCE_DIR}/docs/options.md
                 -P ${CMAKE_SOURCE_DIR}/cmake/CheckOptionsDoc.cmake)
set_tests_properties(docs_options_up_to_date PROPERTIES LABELS cli)

# The inspector's widget-free logic (famc::inspector_core): GTest, no display, no QApplication.
if(FAMC_BUILD_GUI)
  set(FAMC_INSPECTOR_CORE_TEST_SOURCES
    inspector_core/colour_maps_test.cpp inspector_core/heatmap_values_test.cpp
    inspector_core/inspection_session_test.cpp
    inspector_core/report_html_test.cpp inspector_core/screenshot_sidecar_test.cpp)
  foreach(src ${FAMC_INSPECTOR_CORE_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE famc::inspector_core GTest::gtest GTest::gtest_main)
    famc_target_defaults(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS inspector_core)
  endforeach()
  # CI check: widgets/core needs nothing beyond QtCore and the codec.
  get_target_property(qt_core_includes Qt6::Core INTERFACE_INCLUDE_DIRECTORIES)
  foreach(dir ${qt_core_includes})
    if(dir MATCHES "QtCore$")
      set(qt_core_dir ${dir})
    endif()
  endforeach()
  add_test(NAME inspector_core_has_no_widget_deps
           COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_SOURCE_DIR}/widgets/core
                   -DQTCORE_DIR=${qt_core_dir}
                   -P ${CMAKE_SOURCE_DIR}/cmake/CheckInspectorCoreDeps.cmake)
  set_tests_properties(inspector_core_has_no_widget_deps PROPERTIES LABELS inspector_core)
endif()

# Widget/GUI tests: each tests/widgets/*_test.cpp is its own QTest executable (needs X: Xvfb).
if(FAMC_BUILD_GUI)
  find_program(FAMC_XVFB Xvfb)
  set(FAMC_WIDGET_TEST_SOURCES
    widgets/animation_opener_test.cpp widgets/animation_view_test.cpp
    widgets/baseline_image_test.cpp widgets/comparison_views_test.cpp
    widgets/decoded_export_test.cpp widgets/difference_overlay_test.cpp
    widgets/encode_controller_test.cpp widgets/encode_panel_test.cpp
    widgets/error_histogram_test.cpp widgets/gui_stress_test.cpp widgets/heatmap_panel_test.cpp
    widgets/heatmap_test.cpp
    widgets/inspection_docks_test.cpp widgets/inspector_comfort_test.cpp
    widgets/inspector_status_bar_test.cpp widgets/inspector_window_test.cpp
    widgets/live_encode_test.cpp widgets/live_encoding_test.cpp widgets/picture_measures_test.cpp
    widgets/rd_chart_test.cpp
    widgets/readouts_panel_test.cpp widgets/report_cli_test.cpp widgets/report_test.cpp
    widgets/screenshot_export_test.cpp widgets/session_export_test.cpp
    widgets/shared_camera_test.cpp widgets/shortcut_cheat_sheet_test.cpp
    widgets/sidecar_params_test.cpp widgets/timeline_widget_test.cpp
    widgets/vertex_info_panel_test.cpp widgets/vertex_picker_test.cpp
    widgets/vtk_view_widget_test.cpp)
  foreach(src ${FAMC_WIDGET_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(${name} PRIVATE famc::widgets Qt6::Test)
    famc_test_support(${name})
    add_dependencies(${name} famc_sample)
    # With Xvfb each test has an X server of its own, so the GUI tests run in parallel (their
    # responsiveness checks count GUI-thread CPU time, not wall time, so load does not fail them);
    # without it they share $DISPLAY, one at a time.
    if(FAMC_XVFB)
      add_test(NAME gui.${name}
               COMMAND bash ${CMAKE_SOURCE_DIR}/cmake/run-with-own-xvfb.sh $<TARGET_FILE:${name}>)
      set_tests_properties(gui.${name} PROPERTIES LABELS gui TIMEOUT 300)
    else()
      add_test(NAME gui.${name} COMMAND ${name})
      set_tests_properties(gui.${name} PROPERTIES LABELS gui TIMEOUT 300 RESOURCE_LOCK display)
    endif()
  endforeach()
  # report_cli_test and sidecar_params_test run the inspector binary (and the latter famc).
  foreach(name report_cli_test sidecar_params_test)
    add_dependencies(${name} famc-inspector famc)
  endforeach()
endif()

if(FAMC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# libFuzzer targets (clang): tests/fuzz; run by cmake/run-fuzzers.sh.
if(FAMC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(FAMC_BUILD_PLAYER AND EXISTS ${CMAKE_SOURCE_DIR}/app/player)
  add_subdirectory(player)
endif()

# Every executable's command line (--help, --version, usage errors, nothing written before the
# arguments are valid): the executables that this configuration builds.
add_executable(executables_cli_test cli/executables_cli_test.cpp)
target_link_libraries(executables_cli_test PRIVATE GTest::gtest GTest::gtest_main)
famc_test_support(executables_cli_test)
add_dependencies(executables_cli_test famc famc-make-sample)
foreach(exe famc-inspector famc-play famc-bench)
  if(TARGET ${exe})
    add_dependencies(executables_cli_test ${exe})
  endif()
endforeach()
gtest_discover_tests(executables_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# support/test_paths.h: "" for an executable this configuration does not build.
foreach(exe famc-inspector famc-play famc-bench)
  string(REPLACE "-" "_" var ${exe})
  set(famc_path_${var} "")
  if(TARGET ${exe})
    set(famc_path_${var} "$<TARGET_FILE:${exe}>")
  endif()
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp CONTENT
"// Generated by tests/CMakeLists.txt: this build tree's paths (see support/test_paths.h).
#include \"test_paths.h\"
namespace famc::testing::paths {
const char* FixturesDir() { return R\"(${FAMC_TESTS_DIR}/fixtures)\"; }
const char* BuildDir() { return R\"(${CMAKE_BINARY_DIR})\"; }
const char* SharedDataDir() { return R\"(${FAMC_SHARED_DATA_DIR})\"; }
const char* PlayerBaselinesDir() { return R\"(${FAMC_TESTS_DIR}/player/baselines)\"; }
const char* FamcCli() { return R\"($<TARGET_FILE:famc>)\"; }
const char* MakeSample() { return R\"($<TARGET_FILE:famc-make-sample>)\"; }
const char* Inspector() { return R\"(${famc_path_famc_inspector})\"; }
const char* Player() { return R\"(${famc_path_famc_play})\"; }
const char* Bench() { return R\"(${famc_path_famc_bench})\"; }
}  // namespace famc::testing::paths
")
