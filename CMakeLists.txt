cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK exports a target that links MPI::MPI_C.
project(famc_inspector VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(FAMC_BUILD_GUI "Build the Qt6/VTK inspector and the widgets library" ON)
option(FAMC_BUILD_PLAYER "Build the GLFW GPU player" ON)
option(FAMC_BUILD_TESTS "Build the unit and GUI tests" ON)
option(FAMC_BUILD_BENCH "Build the benchmarks in tests/bench" ON)
option(FAMC_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(FAMC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(cmake/FamcCompileOptions.cmake)

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(draco REQUIRED)
find_package(TinyGLTF REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED)

add_subdirectory(codec)
if(FAMC_BUILD_GUI)
  # Order matters on Debian: MPI before VTK; always list VTK components (a bare call tries Qt5).
  find_package(MPI COMPONENTS C REQUIRED)
  find_package(VTK REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor RenderingCore RenderingOpenGL2 RenderingAnnotation
    RenderingFreeType RenderingContextOpenGL2 InteractionStyle FiltersCore FiltersGeneral
    FiltersSources IOImage)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Concurrent
    PrintSupport Test)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(shaders)
if(FAMC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(examples)
