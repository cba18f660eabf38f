// Where the tests find this build's executables and data: absolute paths into this build tree and
// clone ("" for an executable that this configuration does not build).
//
// They are defined in one source that CMake generates per build tree (famc_test_paths in
// tests/CMakeLists.txt) rather than passed as -D definitions, so that no other test object holds
// the clone's folder: the compiler cache outside the clone then serves a clone in another folder
// (CI) too. Thread safety: constant strings, safe from any thread.
#pragma once

namespace famc::testing::paths {

const char* FixturesDir();         // tests/fixtures of the clone
const char* BuildDir();            // the build tree (CMAKE_BINARY_DIR)
const char* SharedDataDir();       // ../shared/data as configured (FAMC_SHARED_DATA_DIR)
const char* PlayerBaselinesDir();  // tests/player/baselines of the clone
const char* FamcCli();             // the famc executable
const char* MakeSample();          // famc-make-sample
const char* Inspector();           // famc-inspector, "" without the GUI
const char* Player();              // famc-play, "" without the player
const char* Bench();               // famc-bench, "" without the benchmarks

}  // namespace famc::testing::paths
