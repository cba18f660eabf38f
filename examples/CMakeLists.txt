# Example programs of the codec library's public API (built in CI; run by a CTest smoke test).
add_executable(encode_decode_kg encode_decode_kg.cpp)
target_link_libraries(encode_decode_kg PRIVATE famc::codec)
famc_target_defaults(encode_decode_kg)
if(FAMC_BUILD_TESTS)
  # The example on the bundled sample: prints the counts and a KG below 1 %.
  add_test(NAME example.encode_decode_kg
           COMMAND encode_decode_kg ${CMAKE_BINARY_DIR}/sample/sample.pc2
                   ${CMAKE_CURRENT_BINARY_DIR}/sample.famc)
  set_tests_properties(example.encode_decode_kg PROPERTIES LABELS codec
    PASS_REGULAR_EXPRESSION "^2204 vertices x 60 frames: [0-9]+ bytes, [0-9.]+ bpfv, KG 0\\.[0-9]+")
endif()
