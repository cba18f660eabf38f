# libFuzzer targets (clang only). Each tests/fuzz/fuzz_NAME.cpp becomes the executable fuzz_NAME,
# linked against famc_codec_fuzz: the codec's own sources built again with coverage, ASan and
# UBSan, and FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION (CRCs accepted, see codec/src/crc32.h).
# Seeds: tests/fuzz/corpus/NAME/. Run them all: bash cmake/run-fuzzers.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FAMC_BUILD_FUZZERS needs clang: configure with "
                      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()

set(FAMC_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)

# Only the decoding and reading side: the encoder and the analysis code are not fuzzed (and
# skipping them keeps the build short in CI).
get_target_property(FAMC_CODEC_FUZZ_SOURCES famc_codec SOURCES)
# codec/CMakeLists.txt lists its sources relative to codec/.
list(TRANSFORM FAMC_CODEC_FUZZ_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/codec/ REGEX "^src/")
list(FILTER FAMC_CODEC_FUZZ_SOURCES EXCLUDE REGEX
     "/(encoder|segmentation|cluster_stats|virtual_edges|mesh_edges|rate_control|rd_[a-z]+|metrics_[a-z]+)\\.cpp$")
add_library(famc_codec_fuzz STATIC ${FAMC_CODEC_FUZZ_SOURCES})
target_include_directories(famc_codec_fuzz PUBLIC ${CMAKE_SOURCE_DIR}/codec/include
                                                  ${CMAKE_SOURCE_DIR}/codec/src)
target_link_libraries(famc_codec_fuzz PUBLIC Threads::Threads
                                      PRIVATE Eigen3::Eigen OpenMeshCore draco::draco
                                              nlohmann_json::nlohmann_json)
target_include_directories(famc_codec_fuzz SYSTEM PUBLIC
                           $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(famc_codec_fuzz PUBLIC FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
                                           PRIVATE _USE_MATH_DEFINES)
target_compile_options(famc_codec_fuzz PUBLIC ${FAMC_FUZZ_SANITIZERS}
                                       PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(famc_codec_fuzz PUBLIC -fsanitize=address,undefined)

add_custom_target(fuzzers)
set(FAMC_FUZZ_SOURCES
  fuzz_decode.cpp fuzz_gltf.cpp fuzz_mdd.cpp fuzz_obj.cpp fuzz_off.cpp fuzz_pc2.cpp fuzz_ply.cpp
  fuzz_probe.cpp fuzz_wrl.cpp)
foreach(src ${FAMC_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE famc_codec_fuzz)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name})
endforeach()

