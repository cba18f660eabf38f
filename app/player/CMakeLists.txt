# famc-play: the GLFW GPU player. GL entry points come from <GL/glcorearb.h> with
# GL_GLEXT_PROTOTYPES, linked against libGL (no loader); see gl_api.h.
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
find_package(ZLIB REQUIRED)

# Everything but main.cpp, as a library the tests link too.
file(GLOB FAMC_PLAYER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FAMC_PLAYER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(famc_player STATIC ${FAMC_PLAYER_SOURCES})
add_library(famc::player ALIAS famc_player)
target_include_directories(famc_player PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(famc_player PUBLIC famc::codec famc::shaders glfw OpenGL::GL ZLIB::ZLIB)
famc_target_defaults(famc_player)

add_executable(famc-play ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(famc-play PRIVATE famc_player)
famc_target_defaults(famc-play)
