# famc::codec: the codec library. std + Eigen + OpenMesh + Draco only; never Qt or VTK
# (tests/codec_has_no_gui_deps checks it).
file(GLOB FAMC_CODEC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(famc_codec STATIC ${FAMC_CODEC_SOURCES})
add_library(famc::codec ALIAS famc_codec)
target_include_directories(famc_codec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(famc_codec PUBLIC Threads::Threads
                                 PRIVATE Eigen3::Eigen OpenMeshCore draco::draco)
target_compile_definitions(famc_codec PRIVATE _USE_MATH_DEFINES)
set_target_properties(famc_codec PROPERTIES POSITION_INDEPENDENT_CODE ON)
famc_target_defaults(famc_codec)
