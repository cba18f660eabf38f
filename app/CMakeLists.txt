find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# The `famc` command line: links only the codec. Each app/cli/cmd_*.cpp registers one subcommand.
file(GLOB FAMC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(famc ${FAMC_CLI_SOURCES})
target_link_libraries(famc PRIVATE famc::codec CLI11::CLI11 nlohmann_json::nlohmann_json)
famc_target_defaults(famc)

# The bundled sample: generated at build time by the project's own program (nothing big committed).
add_executable(famc-make-sample ${CMAKE_CURRENT_SOURCE_DIR}/sample/make_sample.cpp)
target_link_libraries(famc-make-sample PRIVATE famc::codec)
famc_target_defaults(famc-make-sample)
set(FAMC_SAMPLE_DIR ${CMAKE_BINARY_DIR}/sample)
add_custom_command(OUTPUT ${FAMC_SAMPLE_DIR}/sample.pc2 ${FAMC_SAMPLE_DIR}/sample.obj
                   COMMAND famc-make-sample ${FAMC_SAMPLE_DIR}/sample.pc2
                   DEPENDS famc-make-sample
                   COMMENT "Generating the bundled sample animation")
add_custom_target(famc_sample ALL DEPENDS ${FAMC_SAMPLE_DIR}/sample.pc2)

if(FAMC_BUILD_GUI)
  file(GLOB FAMC_INSPECTOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inspector/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/inspector/*.h)
  add_executable(famc-inspector ${FAMC_INSPECTOR_SOURCES})
  set_target_properties(famc-inspector PROPERTIES AUTOMOC ON)
  target_link_libraries(famc-inspector PRIVATE famc::widgets)
  famc_target_defaults(famc-inspector)
  add_dependencies(famc-inspector famc_sample)
endif()

if(FAMC_BUILD_PLAYER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/player)
  add_subdirectory(player)
endif()
